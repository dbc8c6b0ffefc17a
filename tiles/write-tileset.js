export async function writeTileset() { throw new Error('not yet'); }
