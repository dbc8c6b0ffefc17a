// A 3d-tiles-renderer plugin that answers the renderer's requests under `base` from a tileset in
// memory (the library's memoryStore(): path -> bytes), so that a tileset built in the page streams
// without a server. Every fetch of the renderer (tileset.json, each GLB) goes through plugins'
// fetchData before the network; a path the store does not hold answers 404, as a server would.
export class MemoryTilesPlugin {
  constructor(files, base) {
    this.name = 'MEMORY_TILES_PLUGIN';
    this.files = files;
    this.base = String(base);
  }

  fetchData(url) {
    const href = String(url);
    if (!href.startsWith(this.base)) return null;
    const path = decodeURIComponent(href.slice(this.base.length).split(/[?#]/)[0]);
    const bytes = this.files.get(path);
    return Promise.resolve(
      bytes ? new Response(bytes) : new Response(null, { status: 404, statusText: `${path} is not in the tileset` }),
    );
  }
}
