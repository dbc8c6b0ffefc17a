// The worker side of a build in workers (wasm/async-build.js): each region of a build is a session
// in this worker's wasm instance (src/build/regions/region_session.h), kept between the coordinator's calls. The
// coordinator names a session by build and region; every call after 'region.build' finds it again.
import { moduleOf } from './module-of.js';
import { createHeap, sliceOut } from './heap.js';

function sessionsOf(state) {
  let sessions = state.get('regions');
  if (!sessions) state.set('regions', (sessions = new Map()));
  return sessions;
}

const keyOf = ({ build, region }) => `${build}:${region}`;

function sessionFor(payload, state) {
  const session = sessionsOf(state).get(keyOf(payload));
  if (!session) throw new Error(`no region ${payload.region} of build ${payload.build} in this worker`);
  // The numbers of the region's last records, which the coordinator gives with its next call.
  if (payload.first) session.assignNumbers(payload.first);
  return session;
}

export const regionJobs = {
  'region.build': async (payload, { lod, state }) => {
    const Module = moduleOf(lod);
    const { copyOf, handOver } = createHeap(Module);
    const sessions = sessionsOf(state);
    sessions.get(keyOf(payload))?.delete();
    const session = new Module.RegionSessionHandle(payload.surface, payload.options);
    const { bytes } = payload;
    const message = handOver([copyOf(bytes)], (pointer) => session.build(pointer, bytes.byteLength));
    if (message) {
      session.delete();
      throw new Error(message);
    }
    sessions.set(keyOf(payload), session);
    return { result: { memoryBytes: Module.HEAPU8.length } };
  },
  'region.prepare': async (payload, { state }) => {
    const histogram = sessionFor(payload, state).prepare(payload.options, payload.fewest, payload.levelVertices);
    return { result: histogram, transfer: [histogram.buffer] };
  },
  'region.admit': async (payload, { state }) => ({
    result: sessionFor(payload, state).admit(payload.bound, payload.most),
  }),
  'region.contract': async (payload, { lod, state }) => {
    const Module = moduleOf(lod);
    const round = sessionFor(payload, state).contract();
    round.records = sliceOut(Module, round.records, Uint32Array);
    round.memoryBytes = Module.HEAPU8.length;
    return { result: round, transfer: [round.records.buffer, round.steps.buffer] };
  },
  'region.export': async (payload, { lod, state }) => {
    const session = sessionFor(payload, state);
    const bytes = sliceOut(moduleOf(lod), session.exportParts());
    session.delete();
    sessionsOf(state).delete(keyOf(payload));
    return { result: bytes, transfer: [bytes.buffer] };
  },
  'region.close': async ({ build }, { state }) => {
    const sessions = sessionsOf(state);
    for (const [key, session] of sessions)
      if (key.startsWith(`${build}:`)) {
        session.delete();
        sessions.delete(key);
      }
    return { result: null };
  },
};
