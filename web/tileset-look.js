// How the demo's tileset mode draws its tiles: like the mesh mode's terrain (web/viewer.js), the same
// hypsometric colours by height (web/colours.js), the same matte material under the same lights,
// smooth-shaded with the tiles' own normals (from the DEM: tiles/normals.js). A 3d-tiles-renderer
// plugin: each tile's model is coloured once, when it is parsed, by the height of each vertex above
// the ellipsoid (an ECEF tileset) or its z (a local one); the range is the tileset's own
// (tileset.json's extras.heights, written by tiles/write-tileset.js), else the root's region.
import { BufferAttribute, Color, Vector3 } from 'three';
import { heightColours } from './colours.js';

const UNIFORM = new Color(0xb8bec8); // web/colours.js uniformColours: the mesh mode's box unchecked

export class TilesetLookPlugin {
  constructor({ colourByHeight = true } = {}) {
    this.name = 'RLOD_TILESET_LOOK';
    this.colourByHeight = colourByHeight;
    this.tiles = null;
    this.materials = new Set();
  }

  init(tiles) {
    this.tiles = tiles;
  }

  /** [min, max] heights of the tileset's terrain. */
  range() {
    const json = this.tiles.rootTileset;
    const own = json?.extras?.heights;
    if (Array.isArray(own) && own.length === 2) return own;
    const region = json?.root?.boundingVolume?.region;
    return region ? [region[4], region[5]] : [0, 1];
  }

  processTileModel(scene) {
    const ecef = this.tiles.rootTileset?.extras?.frame !== 'local';
    const [low, high] = this.range();
    const ellipsoid = this.tiles.ellipsoid;
    const p = new Vector3(),
      carto = {};
    scene.updateMatrixWorld(true); // not in the scene graph yet: world is the tileset's frame here
    scene.traverse((mesh) => {
      if (!mesh.isMesh) return;
      const position = mesh.geometry.attributes.position;
      // heightColours reads z: the vertices' heights as a z column
      const heights = new Float32Array(3 * position.count);
      for (let i = 0; i < position.count; i++) {
        p.fromBufferAttribute(position, i).applyMatrix4(mesh.matrixWorld);
        heights[3 * i + 2] = ecef ? ellipsoid.getPositionToCartographic(p, carto).height : p.z;
      }
      const colours = new Float32Array(3 * position.count);
      heightColours(heights, low, high, colours);
      mesh.geometry.setAttribute('color', new BufferAttribute(colours, 3));
      const m = mesh.material;
      m.roughness = 0.92; // the mesh mode's
      m.metalness = 0;
      this.materials.add(m);
      m.addEventListener('dispose', () => this.materials.delete(m));
      this.#paint(m);
    });
  }

  /** The "colour by height" box. */
  setColourByHeight(on) {
    this.colourByHeight = on;
    for (const m of this.materials) this.#paint(m);
  }

  #paint(m) {
    m.vertexColors = this.colourByHeight;
    m.color.copy(this.colourByHeight ? new Color(1, 1, 1) : UNIFORM);
    m.needsUpdate = true;
  }
}
