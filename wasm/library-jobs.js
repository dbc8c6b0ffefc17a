// Every kind of job the library's own workers run, gathered for the worker entries: each feature
// brings its own (builds in workers: wasm/region-jobs.js; terrain tiles: tiles/tile-jobs.js).
import { regionJobs } from './region-jobs.js';
import { tileJobs } from '../tiles/tile-jobs.js';

export const libraryJobs = { ...regionJobs, ...tileJobs };
