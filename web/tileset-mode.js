// The demo's tileset mode: a 3D Tiles tileset streamed by 3d-tiles-renderer into the page's scene,
// either served (the bundled tileset, scripts/demo-tileset.mjs) or held in memory (a GeoTIFF tiled
// in the page: web/tile-dem.js). The renderer picks tiles by screen-space error (errorTarget, in
// pixels) for the viewer's camera on every draw; the mode reports what it drew: tiles loaded, tiles
// shown, triangles drawn. The viewer draws on demand, so each finished download asks for a draw.
import * as THREE from 'three';
import { TilesRenderer } from '3d-tiles-renderer';
import { ReorientationPlugin } from '3d-tiles-renderer/plugins';
import { MemoryTilesPlugin } from './memory-tiles.js';
import { TilesetLookPlugin } from './tileset-look.js';

let opened = 0;

export class TilesetMode {
  /** onStats({ loaded, shown, triangles, pending, errorTarget }): after every draw in this mode. */
  constructor(viewer, { onStats = () => {} } = {}) {
    this.viewer = viewer;
    this.onStats = onStats;
    this.tiles = null;
    this.errorTarget = 8;
    this.look = null;
    // ReorientationPlugin turns a tileset to stand y-up at the origin (an ECEF one by its
    // latitude and longitude); this group turns y-up to the viewer's z-up.
    this.holder = new THREE.Group();
    this.holder.rotation.x = Math.PI / 2;
    viewer.scene.add(this.holder);
    this.stats = { loaded: 0, shown: 0, triangles: 0, pending: 0, errorTarget: this.errorTarget };
    viewer.beforeRender.push(() => this.#update());
    viewer.afterRender.push(() => this.#measure());
  }

  get active() {
    return this.tiles !== null;
  }

  /**
   * Streams a tileset: { url } of its tileset.json, or { files } (a memoryStore's path -> bytes).
   * Resolves once its root is loaded and the camera frames it.
   */
  open(source) {
    this.close();
    let url = source.url;
    // The mesh mode's look (web/tileset-look.js), its colour box as the viewer has it now.
    this.look = new TilesetLookPlugin({ colourByHeight: this.viewer.colourByHeight });
    const plugins = [new ReorientationPlugin({ up: '+z', recenter: true }), this.look];
    if (source.files) {
      // A URL of the page's origin that never reaches the network: the plugin answers it.
      const base = new URL(`memory-tileset/${++opened}/`, location.href).href;
      plugins.push(new MemoryTilesPlugin(source.files, base));
      url = `${base}tileset.json`;
    }
    const tiles = new TilesRenderer(url);
    for (const p of plugins) tiles.registerPlugin(p);
    tiles.errorTarget = this.errorTarget;
    tiles.setCamera(this.viewer.camera);
    tiles.setResolutionFromRenderer(this.viewer.camera, this.viewer.renderer);
    const redraw = () => this.viewer.requestRender();
    for (const type of ['needs-update', 'load-model', 'dispose-model', 'tiles-load-end'])
      tiles.addEventListener(type, redraw);
    this.tiles = tiles;
    this.holder.add(tiles.group);
    this.viewer.terrain.visible = false;
    this.viewer.overlay.visible = false;
    this.resize = () => tiles.setResolutionFromRenderer(this.viewer.camera, this.viewer.renderer);
    this.viewer.onResize.push(this.resize);
    const rooted = new Promise((resolve, reject) => {
      tiles.addEventListener('load-root-tileset', () => {
        this.#frame();
        resolve();
      });
      tiles.addEventListener('load-error', ({ error, url: failed }) => {
        if (!tiles.root) reject(new Error(`could not load ${failed}: ${error?.message ?? error}`));
      });
    });
    this.viewer.requestRender();
    return rooted;
  }

  /** The largest screen-space error, in pixels, a drawn tile may have. */
  setErrorTarget(pixels) {
    this.errorTarget = pixels;
    if (this.tiles) this.tiles.errorTarget = pixels;
    this.viewer.requestRender();
  }

  /** The "colour by height" box. */
  setColourByHeight(on) {
    this.look?.setColourByHeight(on);
    this.viewer.requestRender();
  }

  /** Back to the viewer's own mesh. */
  close() {
    if (!this.tiles) return;
    this.holder.remove(this.tiles.group);
    this.tiles.dispose();
    this.tiles = null;
    this.look = null;
    this.viewer.onResize.splice(this.viewer.onResize.indexOf(this.resize), 1);
    this.viewer.terrain.visible = true;
    this.viewer.overlay.visible = true;
    this.viewer.requestRender();
  }

  /**
   * The camera over the root tile's bounding sphere, looking down from the south, and the sun where
   * the mesh mode puts it. Everything a previous mesh set (a model's orbit limits, its scale) is set
   * again: after Spot, its small maxDistance held the camera inside the tileset.
   */
  #frame() {
    const sphere = new THREE.Sphere();
    if (!this.tiles.getBoundingSphere(sphere)) return;
    this.holder.updateMatrixWorld(true);
    sphere.applyMatrix4(this.tiles.group.matrixWorld);
    const { camera, controls } = this.viewer;
    const r = sphere.radius;
    controls.target.copy(sphere.center);
    camera.position.copy(sphere.center).add(new THREE.Vector3(0, -1.5 * r, 1.1 * r));
    camera.near = r / 500;
    camera.far = r * 20;
    camera.updateProjectionMatrix();
    camera.lookAt(sphere.center);
    controls.minDistance = 0;
    controls.maxDistance = r * 12;
    controls.update();
    const { sun } = this.viewer;
    sun.position.copy(sphere.center).add(new THREE.Vector3(-0.6, -0.4, 0.7).multiplyScalar(r * 3));
    sun.target.position.copy(sphere.center);
    this.viewer.requestRender();
  }

  #update() {
    if (!this.tiles) return;
    this.viewer.camera.updateMatrixWorld();
    this.tiles.update();
  }

  #measure() {
    if (!this.tiles) return;
    const { stats } = this.tiles;
    this.stats = {
      loaded: countLoaded(this.tiles),
      shown: this.tiles.visibleTiles.size,
      triangles: this.viewer.renderer.info.render.triangles, // what this draw sent, skirts included
      pending: stats.queued + stats.downloading + stats.parsing,
      errorTarget: this.errorTarget,
    };
    // A download still running: draw again when the next frame comes, to pick its tile up.
    if (this.stats.pending > 0) this.viewer.requestRender();
    this.onStats(this.stats);
  }
}

/** Tiles whose content is in memory (loaded and parsed), shown or not. */
function countLoaded(tiles) {
  let n = 0;
  tiles.forEachLoadedModel(() => n++);
  return n;
}
