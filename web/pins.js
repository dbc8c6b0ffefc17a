// Pinned vertices and edges: the set the next build will keep, their markers in the view, and picking
// (which vertex or edge a click means). Picking raycasts with three-mesh-bvh against the level on
// screen; a BVH per level is built on the first click on that level and kept.
import * as THREE from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';

const PRESENT = new THREE.Color(0x3ddc97); // pinned and present in the shown level
const PENDING = new THREE.Color(0xffb020); // pinned, not built yet (and missing from the shown level)
const MAX_MARKERS = 4096;

export class Pins {
  constructor(viewer) {
    this.viewer = viewer;
    this.vertices = new Set();
    this.edges = new Map(); // "a,b" (a < b) -> [a, b]
    this.bvhs = new Map(); // level -> MeshBVH
    this.raycaster = new THREE.Raycaster();

    this.markers = new THREE.InstancedMesh(
      new THREE.SphereGeometry(1, 16, 12),
      // Drawn over the terrain: a pin must stay visible even where a coarse level passes above it.
      new THREE.MeshStandardMaterial({ roughness: 0.4, emissive: 0x222222, depthTest: false }),
      MAX_MARKERS,
    );
    this.markers.renderOrder = 3;
    this.markers.count = 0;
    this.markers.frustumCulled = false;
    viewer.overlay.add(this.markers);

    this.edgeMaterial = new LineMaterial({ color: 0xff4fd8, linewidth: 4, depthTest: false, transparent: true });
    this.edgeLines = new LineSegments2(new LineSegmentsGeometry(), this.edgeMaterial);
    this.edgeLines.renderOrder = 2;
    this.edgeLines.frustumCulled = false;
    viewer.overlay.add(this.edgeLines);
    viewer.onResize.push((w, h) => this.edgeMaterial.resolution.set(w, h));
  }

  get count() {
    return this.vertices.size;
  }
  pinnedArray() {
    return [...this.vertices].sort((a, b) => a - b);
  }
  edgeArray() {
    return [...this.edges.values()].flat();
  }

  clear() {
    this.vertices.clear();
    this.edges.clear();
  }

  /** A new mesh invalidates ids and BVHs; a rebuild of the same mesh only the BVHs. */
  resetPicking() {
    for (const bvh of this.bvhs.values()) bvh.geometry.dispose();
    this.bvhs.clear();
  }

  pinVertex(v) {
    this.vertices.add(v);
  }

  unpinVertex(v) {
    this.vertices.delete(v);
    for (const [k, [a, b]] of this.edges) if (a === v || b === v) this.edges.delete(k);
  }

  pinEdge(a, b) {
    const [p, q] = a < b ? [a, b] : [b, a];
    this.edges.set(`${p},${q}`, [p, q]);
    this.vertices.add(p);
    this.vertices.add(q);
  }

  bvhFor(level) {
    let bvh = this.bvhs.get(level);
    if (!bvh) {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', this.viewer.geometry.attributes.position);
      // Own copy of the index: the BVH is built in indirect mode anyway, but the level's attribute is
      // on the GPU and must stay untouched.
      g.setIndex(new THREE.BufferAttribute(this.viewer.levelIndices(level).slice(), 1));
      bvh = new MeshBVH(g, { indirect: true });
      this.bvhs.set(level, bvh);
    }
    return bvh;
  }

  /**
   * The triangle under the pointer on a level: { tri: [a, b, c], point (world) } or null.
   * ndc: pointer in normalised device coordinates.
   */
  hit(ndc, level) {
    const { viewer } = this;
    if (!viewer.mesh) return null;
    this.raycaster.setFromCamera(ndc, viewer.camera);
    const toLocal = viewer.mesh.matrixWorld.clone().invert();
    const ray = this.raycaster.ray.clone().applyMatrix4(toLocal);
    const bvh = this.bvhFor(level);
    const found = bvh.raycastFirst(ray, THREE.DoubleSide);
    if (!found) return null;
    const index = bvh.geometry.index.array;
    const f = found.faceIndex;
    const tri = [index[3 * f], index[3 * f + 1], index[3 * f + 2]];
    return { tri, point: found.point.clone().applyMatrix4(viewer.mesh.matrixWorld) };
  }

  /** Nearest corner of the hit triangle. */
  nearestVertex({ tri, point }) {
    let best = -1,
      bestD = Infinity;
    const p = new THREE.Vector3();
    for (const v of tri) {
      const d = this.viewer.vertexWorld(v, p).distanceToSquared(point);
      if (d < bestD) {
        bestD = d;
        best = v;
      }
    }
    return best;
  }

  /** Nearest side of the hit triangle, as [a, b]. */
  nearestEdge({ tri, point }) {
    const seg = new THREE.Line3();
    const closest = new THREE.Vector3();
    let best = null,
      bestD = Infinity;
    for (let e = 0; e < 3; e++) {
      const a = tri[e],
        b = tri[(e + 1) % 3];
      this.viewer.vertexWorld(a, seg.start);
      this.viewer.vertexWorld(b, seg.end);
      seg.closestPointToPoint(point, true, closest);
      const d = closest.distanceToSquared(point);
      if (d < bestD) {
        bestD = d;
        best = [a, b];
      }
    }
    return best;
  }

  /** Redraw markers and pinned edges; colour marks whether each pin is in the level on screen. */
  update(levelIndices) {
    const { viewer } = this;
    const present = new Set();
    if (levelIndices && this.vertices.size) {
      // A byte mask, not Set lookups: this runs on every level switch over up to millions of ids.
      const n = viewer.geometry.attributes.position.count;
      const mark = new Uint8Array(n);
      for (const v of this.vertices) mark[v] = 1;
      let left = this.vertices.size;
      for (let i = 0; i < levelIndices.length && left > 0; i++) {
        const v = levelIndices[i];
        if (mark[v] === 1) {
          mark[v] = 2;
          present.add(v);
          left--;
        }
      }
    }
    const m = new THREE.Matrix4();
    const p = new THREE.Vector3();
    const s = viewer.markerRadius || 1;
    let i = 0;
    for (const v of this.vertices) {
      if (i >= MAX_MARKERS) break;
      viewer.vertexWorld(v, p);
      m.makeScale(s, s, s).setPosition(p);
      this.markers.setMatrixAt(i, m);
      this.markers.setColorAt(i, present.has(v) ? PRESENT : PENDING);
      i++;
    }
    this.markers.count = i;
    this.markers.instanceMatrix.needsUpdate = true;
    if (this.markers.instanceColor) this.markers.instanceColor.needsUpdate = true;

    const points = [];
    const a = new THREE.Vector3(),
      b = new THREE.Vector3();
    for (const [u, v] of this.edges.values()) {
      viewer.vertexWorld(u, a);
      viewer.vertexWorld(v, b);
      points.push(a.x, a.y, a.z, b.x, b.y, b.z);
    }
    this.edgeLines.geometry.dispose();
    this.edgeLines.geometry = new LineSegmentsGeometry();
    if (points.length) this.edgeLines.geometry.setPositions(points);
    this.edgeLines.visible = points.length > 0;
    viewer.requestRender();
    return present.size;
  }
}
