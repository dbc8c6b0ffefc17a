// The 3D view: one shared vertex buffer for the whole hierarchy, one prebuilt index BufferAttribute per
// level, and a level switch that is nothing but geometry.setIndex(). A cut (levels mixed, from the
// worker) has an index attribute of its own, rewritten in place on each camera step, so going back to
// a level is again just setIndex(). Also lights, camera framing, wireframe overlay, colour by height
// and the render-on-demand loop. A surface-mode mesh (a 3D model, not a terrain) brings its own vertex
// attributes and materials (web/surface-look.js) and its up axis; it is turned to stand z-up in the
// scene rather than exaggerated, and several parts draw as one group per part in each level.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { heightColours, uniformColours } from './colours.js';
import { uniqueEdges, triangleSides } from './edges.js';
import { GrowableIndex } from './growable-index.js';
import { KEPT_ATTRIBUTES } from './mesh/mesh-parts.js';

const WIRE_OPACITY = 0.45;

/**
 * Whether WebGL is drawn by the CPU (no GPU acceleration: SwiftShader, llvmpipe, Microsoft's basic
 * renderer). There every frame costs a fraction of a second whatever the page does, and the visitor
 * is told so. Browsers that hide the renderer's name count as hardware.
 */
function isSoftwareRenderer(gl) {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  return /swiftshader|llvmpipe|softpipe|software|basic render/i.test(String(name));
}

export class Viewer {
  constructor(canvas) {
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({
      canvas,
      antialias: true,
      alpha: true,
      powerPreference: 'high-performance',
    });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.softwareRendering = isSoftwareRenderer(this.renderer.getContext());
    this.scene = new THREE.Scene();
    // No scene background: the canvas is transparent over the page's CSS gradient (see styles.css).
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.1, 1000);
    this.camera.up.set(0, 0, 1); // the library's convention: z is height
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = true;
    this.controls.dampingFactor = 0.12;
    this.onCameraChange = []; // called when the camera moves or the viewport changes size
    this.controls.addEventListener('change', () => {
      this.requestRender();
      for (const f of this.onCameraChange) f();
    });

    // Sky/ground hemisphere for soft fill, a low sun from the south-west for relief.
    this.scene.add(new THREE.HemisphereLight(0xcfe3ff, 0x2a2118, 1.3));
    this.sun = new THREE.DirectionalLight(0xfff2e0, 2.2);
    this.scene.add(this.sun, this.sun.target);

    // z-scale lives on this group so heights can be exaggerated without touching the buffer; for a
    // surface mesh the group turns the model's up axis to z instead.
    this.terrain = new THREE.Group();
    this.scene.add(this.terrain);
    this.overlay = new THREE.Group(); // pins and pinned edges, in world space (not z-scaled)
    this.scene.add(this.overlay);

    this.material = new THREE.MeshStandardMaterial({
      vertexColors: true,
      flatShading: true,
      roughness: 0.92,
      metalness: 0,
      side: THREE.DoubleSide,
      polygonOffset: true,
      polygonOffsetFactor: 1,
      polygonOffsetUnits: 1, // wireframe on top without z-fighting
    });
    this.wireMaterial = new THREE.LineBasicMaterial({ color: 0x0b0d10, transparent: true, opacity: WIRE_OPACITY });
    // A cut's wireframe draws every triangle's sides, so interior edges twice (web/edges.js): at this
    // opacity two passes blend to WIRE_OPACITY, and it looks like the levels' wireframe.
    this.cutWireMaterial = this.wireMaterial.clone();
    this.cutWireMaterial.opacity = 1 - Math.sqrt(1 - WIRE_OPACITY);

    this.geometry = null;
    this.mesh = null;
    this.wire = null;
    this.levelAttributes = [];
    this.levelGroups = null; // per level, [start, count, part] draw groups (a surface mesh of several parts)
    this.surface = null; // the look of a surface mesh (web/surface-look.js), null for a terrain
    this.wireAttributes = new Map();
    this.level = 0;
    this.cutIndex = new GrowableIndex(); // the cut on screen, when cutShown
    this.cutWireIndex = new GrowableIndex();
    this.cutShown = false;
    this.exaggeration = 1;
    this.colourByHeight = true;
    this.wireframe = false;
    this.needsRender = true;
    this.onResize = [];
    // Called around every draw: the tileset mode (web/tileset-mode.js) updates its tiles for the
    // camera just before, and reads what was drawn just after.
    this.beforeRender = [];
    this.afterRender = [];

    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.resize();
    const loop = () => {
      requestAnimationFrame(loop);
      const moved = this.controls.update();
      if (moved || this.needsRender) this.render();
    };
    requestAnimationFrame(loop);
  }

  requestRender() {
    this.needsRender = true;
  }

  render() {
    this.needsRender = false;
    for (const f of this.beforeRender) f();
    this.renderer.render(this.scene, this.camera);
    for (const f of this.afterRender) f();
  }

  resize() {
    const { clientWidth: w, clientHeight: h } = this.canvas.parentElement;
    if (!w || !h) return;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    // The level HUD covers the bottom of the view: shift the image up by half its height so the
    // orbit centre sits in the middle of the visible part.
    const hud = this.canvas.parentElement.querySelector('.hud');
    const lift = hud ? Math.round(hud.offsetHeight / 2 + 8) : 0;
    this.camera.setViewOffset(w, h, 0, lift, w, h);
    this.camera.updateProjectionMatrix();
    for (const f of this.onResize) f(w, h);
    this.requestRender();
    for (const f of this.onCameraChange) f();
  }

  /**
   * A new mesh: replaces the vertex buffer. Levels come separately (setLevels). surface: null for a
   * terrain, else { attributes: { name: Float32Array }, up: 'y' | 'z', look } for a 3D model.
   */
  setMesh(positions, surface = null) {
    this.disposeMesh();
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    if (surface) {
      for (const [name, array] of Object.entries(surface.attributes))
        geometry.setAttribute(name, new THREE.BufferAttribute(array, KEPT_ATTRIBUTES[name]));
    } else {
      geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(positions.length), 3));
    }
    geometry.computeBoundingBox();
    geometry.computeBoundingSphere();
    this.geometry = geometry;
    this.surface = surface?.look ?? null;
    // A y-up model turns a quarter about x (y to z); a terrain keeps z up and its exaggeration.
    this.terrain.rotation.set(surface?.up === 'y' ? Math.PI / 2 : 0, 0, 0);
    this.terrain.scale.set(1, 1, surface ? 1 : this.exaggeration);
    this.terrain.updateMatrixWorld(true);
    this.mesh = new THREE.Mesh(geometry, this.surface ? this.surface.material : this.material);
    this.terrain.add(this.mesh);
    this.updateColours();
    this.frame();
  }

  /** A surface mesh's look changes (a glTF file's own materials arrived after the build was shown). */
  setLook(look) {
    if (!this.surface) return;
    this.surface.dispose();
    this.surface = look;
    this.mesh.material = look.material;
    this.requestRender();
  }

  /** Per-level index attributes: views into one buffer sent by the worker, so no copies. */
  setLevels({ buffer, offsets, groups = null }) {
    const all = new Uint32Array(buffer);
    this.levelGroups = groups;
    this.levelAttributes = [];
    for (let i = 0; i + 1 < offsets.length; i++) {
      this.levelAttributes.push(new THREE.BufferAttribute(all.subarray(offsets[i], offsets[i + 1]), 1));
    }
    for (const a of this.wireAttributes.values()) a.dispose?.();
    this.wireAttributes.clear();
    if (this.wire) {
      this.terrain.remove(this.wire);
      this.wire.geometry.dispose();
      this.wire = null;
    }
    this.level = -1;
    this.cutShown = false;
  }

  get levelCount() {
    return this.levelAttributes.length;
  }
  levelIndices(i) {
    return this.levelAttributes[i].array;
  }

  /**
   * Switch the shown level: only the index attribute changes (each level's was built once). The
   * caller renders (viewer.render()) after updating anything else on screen, so one switch costs
   * one draw.
   */
  showLevel(i) {
    this.level = i;
    this.cutShown = false;
    this.geometry.setIndex(this.levelAttributes[i]);
    this.geometry.setDrawRange(0, Infinity);
    this.geometry.clearGroups();
    for (const [start, count, part] of this.levelGroups?.[i] ?? []) this.geometry.addGroup(start, count, part);
    if (this.wireframe) this.updateWire();
  }

  /** Shows a cut (its indices are copied into the cut's own attribute) instead of a level. */
  showCut(indices) {
    this.cutShown = true;
    this.cutIndex.set(indices);
    this.geometry.setIndex(this.cutIndex.attribute);
    this.geometry.setDrawRange(0, indices.length);
    if (this.wireframe) this.updateWire();
    this.requestRender();
  }

  /** The triangles on screen: the cut's or the level's. */
  shownIndices() {
    return this.cutShown ? this.cutIndex.array : this.levelIndices(this.level);
  }

  setWireframe(on) {
    this.wireframe = on;
    if (on) this.updateWire();
    if (this.wire) this.wire.visible = on;
    this.requestRender();
  }

  updateWire() {
    if (!this.geometry || (this.level < 0 && !this.cutShown)) return;
    if (!this.wire) {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', this.geometry.attributes.position); // shared, not copied
      this.wire = new THREE.LineSegments(g, this.wireMaterial);
      this.wire.frustumCulled = false;
      this.terrain.add(this.wire);
    }
    if (this.cutShown) {
      const n = this.cutIndex.count * 2;
      this.cutWireIndex.write(n, (out) => triangleSides(this.cutIndex.array, out));
      this.wire.geometry.setIndex(this.cutWireIndex.attribute);
      this.wire.geometry.setDrawRange(0, n);
      this.wire.material = this.cutWireMaterial;
      this.wire.visible = true;
      return;
    }
    // Edge lists are made on first view of a level and kept, so revisiting stays a pure swap.
    let attr = this.wireAttributes.get(this.level);
    if (!attr) {
      attr = new THREE.BufferAttribute(uniqueEdges(this.levelIndices(this.level)), 1);
      this.wireAttributes.set(this.level, attr);
    }
    this.wire.geometry.setIndex(attr);
    this.wire.geometry.setDrawRange(0, Infinity);
    this.wire.material = this.wireMaterial;
    this.wire.visible = true;
  }

  setColourByHeight(on) {
    this.colourByHeight = on;
    this.updateColours();
  }

  updateColours() {
    if (!this.geometry || this.surface) return; // a surface mesh has its own colours or texture
    const colour = this.geometry.attributes.color;
    const positions = this.geometry.attributes.position.array;
    const { min, max } = this.geometry.boundingBox;
    if (this.colourByHeight) heightColours(positions, min.z, max.z, colour.array);
    else uniformColours(colour.array);
    colour.needsUpdate = true;
    this.requestRender();
  }

  setExaggeration(s) {
    this.exaggeration = s;
    if (this.surface) return; // kept for the next terrain: a model in space is not exaggerated
    this.terrain.scale.set(1, 1, s);
    this.terrain.updateMatrixWorld(true);
    this.requestRender();
  }

  /** Vertex v in world space (exaggerated, or turned up for a surface mesh). */
  vertexWorld(v, target = new THREE.Vector3()) {
    return target.fromArray(this.geometry.attributes.position.array, 3 * v).applyMatrix4(this.terrain.matrixWorld);
  }

  /**
   * A terrain: the camera from the south-east, about 35 degrees up. A model: from the front and a
   * little to the side, 20 degrees up. The whole bounding box in view, the orbit about its centre.
   */
  frame() {
    const box = this.geometry.boundingBox.clone().applyMatrix4(this.terrain.matrixWorld);
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3());
    const radius = Math.max(size.length() / 2, 1e-6);
    const fov = THREE.MathUtils.degToRad(this.camera.fov);
    // A terrain may fill the view (its corners are flat); a model is kept whole, clear of the HUD.
    const distance = (radius / Math.sin(fov / 2)) * (this.surface ? 1.1 : 0.8);
    const dir = (this.surface ? new THREE.Vector3(-0.75, -0.6, 0.35) : new THREE.Vector3(0.35, -0.8, 0.62)).normalize();
    this.camera.position.copy(centre).addScaledVector(dir, distance);
    this.camera.near = distance / 200;
    this.camera.far = distance * 20;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(centre);
    this.controls.maxDistance = distance * 6;
    this.controls.update();
    this.sun.position.copy(centre).add(new THREE.Vector3(-0.6, -0.4, 0.7).multiplyScalar(radius * 3));
    this.sun.target.position.copy(centre);
    this.markerRadius = radius * 0.013;
    this.requestRender();
  }

  disposeMesh() {
    if (!this.mesh) return;
    this.terrain.remove(this.mesh);
    this.geometry.dispose();
    this.surface?.dispose();
    this.surface = null;
    this.levelGroups = null;
    if (this.wire) {
      this.terrain.remove(this.wire);
      this.wire.geometry.dispose();
      this.wire = null;
    }
    this.wireAttributes.clear();
    this.levelAttributes = [];
    this.cutIndex = new GrowableIndex(); // the old attributes went with the old mesh
    this.cutWireIndex = new GrowableIndex();
    this.cutShown = false;
    this.mesh = null;
    this.geometry = null;
  }
}
