// What the app passes to init(). Vite and webpack ship the .wasm themselves: nothing. The test
// writes an esbuild variant of this file (esbuild leaves the .wasm to the app).
export default {};
