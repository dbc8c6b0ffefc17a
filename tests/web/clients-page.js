// The page side of tests/web/clients.test.js, bundled there with esbuild: the real clients of our
// tilesets, run in Chromium with their default options. CesiumJS is the page's global `Cesium`
// (its built Cesium.js, npm `cesium`); 3d-tiles-renderer and three come bundled from npm. Each
// function returns plain figures for the test to judge; none decides pass or fail itself.
import * as THREE from 'three';
import { TilesRenderer } from '3d-tiles-renderer';
import { QuantizedMeshPlugin } from '3d-tiles-renderer/plugins';

const Cesium = globalThis.Cesium;
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

async function until(test, timeoutMs, what) {
  const end = performance.now() + timeoutMs;
  while (!test()) {
    if (performance.now() > end) throw new Error(`timed out waiting for ${what}`);
    await sleep(50);
  }
}

/** A CesiumJS Viewer with nothing from the network: no imagery, no ion, no widgets. */
function viewer(options = {}) {
  Cesium.Ion.defaultAccessToken = undefined;
  const v = new Cesium.Viewer('view', {
    baseLayer: false,
    baseLayerPicker: false,
    geocoder: false,
    animation: false,
    timeline: false,
    homeButton: false,
    sceneModePicker: false,
    navigationHelpButton: false,
    fullscreenButton: false,
    infoBox: false,
    selectionIndicator: false,
    skyBox: false,
    ...options,
  });
  v.scene.globe.baseColor = Cesium.Color.fromCssColorString('#c9c2b4');
  return v;
}

let shown = null;
function replaceViewer(v) {
  shown?.destroy();
  shown = v;
  return v;
}

/**
 * CesiumTerrainProvider.fromUrl(url) with its defaults, then sampleTerrainMostDetailed at `points`
 * ([lon, lat] degrees) and sampleTerrain at each of `zooms`. Returns { mostDetailed: heights,
 * byZoom: { zoom: heights }, errors: the provider's error events }.
 */
window.cesiumSample = async (url, points, zooms) => {
  const provider = await Cesium.CesiumTerrainProvider.fromUrl(url);
  const errors = [];
  provider.errorEvent.addEventListener((e) => errors.push(String(e.message ?? e)));
  const at = () => points.map(([lon, lat]) => Cesium.Cartographic.fromDegrees(lon, lat));
  const detailed = at();
  await Cesium.sampleTerrainMostDetailed(provider, detailed, true);
  const byZoom = {};
  for (const z of zooms) {
    const p = at();
    await Cesium.sampleTerrain(provider, z, p, true);
    byZoom[z] = p.map((c) => c.height ?? null);
  }
  return {
    mostDetailed: detailed.map((c) => c.height ?? null),
    byZoom,
    errors,
    requestMetadata: provider.requestMetadata,
  };
};

/**
 * A Viewer over the quantized-mesh layer (defaults, plus the vertex normals for its lighting),
 * looking at [lon, lat] obliquely from `range` metres; resolves once the globe's tiles are loaded.
 * Returns { heightAtProbe: globe.getHeight at [probeLon, probeLat], drawnLevels, errors }.
 */
window.cesiumTerrainView = async (url, [lon, lat], range, [probeLon, probeLat]) => {
  const terrainProvider = await Cesium.CesiumTerrainProvider.fromUrl(url, { requestVertexNormals: true });
  const errors = [];
  terrainProvider.errorEvent.addEventListener((e) => errors.push(String(e.message ?? e)));
  const v = replaceViewer(viewer({ terrainProvider }));
  v.scene.globe.enableLighting = true;
  v.scene.light = new Cesium.DirectionalLight({
    direction: Cesium.Cartesian3.normalize(new Cesium.Cartesian3(1, 1, -1), new Cesium.Cartesian3()),
  });
  const centre = Cesium.Cartesian3.fromDegrees(lon, lat, 1000);
  v.camera.lookAt(centre, new Cesium.HeadingPitchRange(Cesium.Math.toRadians(20), Cesium.Math.toRadians(-35), range));
  await sleep(500);
  await until(() => v.scene.globe.tilesLoaded, 90_000, 'the globe to load its tiles');
  // getHeight reads the tiles drawn in the last frame: give the render loop a few frames.
  const at = Cesium.Cartographic.fromDegrees(probeLon, probeLat);
  await until(() => v.scene.globe.getHeight(at) !== undefined, 20_000, 'a drawn tile under the probe').catch(() => {});
  // the levels of the tiles drawn (the globe's own list: no public API says what it drew)
  const levels = (v.scene.globe._surface?._tilesToRender ?? []).map((t) => t.level);
  return { heightAtProbe: v.scene.globe.getHeight(at) ?? null, drawnLevels: levels, errors };
};

/**
 * Cesium3DTileset.fromUrl(url) with its defaults in a Viewer, then viewer.zoomTo(tileset); then
 * the camera `farther` times as far. Returns per view the tileset's statistics once its tiles
 * are loaded, and the failures its tileFailed event reported.
 */
window.cesiumTilesetView = async (url, farther) => {
  const v = replaceViewer(viewer());
  const tileset = await Cesium.Cesium3DTileset.fromUrl(url);
  const failed = [];
  tileset.tileFailed.addEventListener((e) => failed.push(`${e.url}: ${e.message}`));
  v.scene.primitives.add(tileset);
  const settle = async (what) => {
    await sleep(500);
    await until(() => tileset.tilesLoaded, 90_000, what);
    await sleep(300);
    const s = tileset.statistics;
    return {
      visited: s.visited,
      selected: s.selected,
      loaded: s.numberOfLoadedTilesTotal,
      requests: s.numberOfTilesWithContentReady,
    };
  };
  await v.zoomTo(tileset);
  const framed = await settle('the tiles of the zoomTo view');
  v.camera.moveBackward(Cesium.Cartesian3.distance(v.camera.positionWC, tileset.boundingSphere.center) * (farther - 1));
  const far = await settle('the tiles of the farther view');
  v.camera.moveForward(
    Cesium.Cartesian3.distance(v.camera.positionWC, tileset.boundingSphere.center) * (1 - 1 / farther),
  );
  await settle('the tiles of the zoomTo view again');
  return { framed, far, failed, topError: tileset.root.geometricError };
};

/**
 * 3d-tiles-renderer streaming `url` (a tileset.json, or a quantized-mesh layer.json through its
 * QuantizedMeshPlugin) for a camera `range` metres above [lon, lat] looking down, first with the
 * renderer's default errorTarget, then with `fineTarget` pixels (down to the finest tiles).
 * Returns per phase the content URIs loaded and their tiles' geometricError, and the load errors.
 */
window.threeStream = async (url, { quantizedMesh, lonLat: [lon, lat], range, fineTarget }) => {
  replaceViewer(null); // a Viewer left drawing would take the page's CPU (WebGL is software here)
  const canvas = document.createElement('canvas');
  canvas.width = 480;
  canvas.height = 360;
  document.body.append(canvas);
  const renderer = new THREE.WebGLRenderer({ canvas });
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 2));
  const camera = new THREE.PerspectiveCamera(60, canvas.width / canvas.height, 10, 1e7);
  const tiles = new TilesRenderer(url);
  if (quantizedMesh) tiles.registerPlugin(new QuantizedMeshPlugin({}));
  scene.add(tiles.group);
  const errors = [];
  const loaded = new Map(); // uri -> geometricError
  tiles.addEventListener('load-error', (e) => errors.push(`${e.url}: ${e.error?.message ?? e.error}`));
  tiles.addEventListener('load-model', ({ tile }) => loaded.set(tile.content?.uri ?? '?', tile.geometricError));
  // The camera above the point, on its ellipsoid normal, looking down, north up.
  const target = tiles.ellipsoid.getCartographicToPosition(
    (lat * Math.PI) / 180,
    (lon * Math.PI) / 180,
    0,
    new THREE.Vector3(),
  );
  tiles.ellipsoid.getCartographicToPosition((lat * Math.PI) / 180, (lon * Math.PI) / 180, range, camera.position);
  camera.up.set(0, 0, 1);
  camera.lookAt(target);
  const frames = async (what) => {
    let calm = 0;
    const end = performance.now() + 90_000;
    while (calm < 10) {
      if (performance.now() > end)
        throw new Error(`timed out streaming ${what}: ${JSON.stringify(tiles.stats)}, ${loaded.size} loaded`);
      camera.updateMatrixWorld();
      tiles.setCamera(camera);
      tiles.setResolutionFromRenderer(camera, renderer);
      tiles.update();
      renderer.render(scene, camera);
      const { queued, downloading, parsing } = tiles.stats;
      calm = queued + downloading + parsing === 0 && tiles.root ? calm + 1 : 0;
      await sleep(30);
    }
    return [...loaded.keys()];
  };
  const byDefault = await frames('with the default errorTarget');
  const defaultTarget = tiles.errorTarget;
  tiles.errorTarget = fineTarget;
  const fine = await frames(`with errorTarget ${fineTarget}`);
  const out = { defaultTarget, byDefault, fine, geometricErrors: Object.fromEntries(loaded), errors };
  tiles.dispose();
  renderer.dispose();
  canvas.remove();
  return out;
};
