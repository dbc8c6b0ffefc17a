// Options of the public API: every check in one place.
//
// The core's options (src/base/options.h) reach JavaScript field by field under the same names; their
// defaults come from there (Module.defaultOptions()) and their ranges are checked there
// (Module.checkOptions), so neither is written here. This file knows only each field's JavaScript
// type, and the wrapper's own options: how the input is laid out and the callbacks.

import { describe } from './describe.js';

const INT32_MAX = 2 ** 31 - 1;
const UINT32_MAX = 2 ** 32 - 1;

// Each check throws a TypeError for a value of the wrong type and a RangeError for one out of range.
function integerIn(min, max) {
  return (value, name, where) => {
    if (typeof value !== 'number' || !Number.isInteger(value))
      throw new TypeError(`${where}: option '${name}' must be an integer, got ${describe(value)}`);
    if (value < min || value > max)
      throw new RangeError(`${where}: option '${name}' must be between ${min} and ${max}, got ${value}`);
  };
}

function ofType(type, what) {
  return (value, name, where) => {
    if (typeof value !== type)
      throw new TypeError(`${where}: option '${name}' must be ${what}, got ${describe(value)}`);
  };
}

// JavaScript type of each core option (its C++ field's type); 'choice' for the enums.
const CORE_TYPES = {
  maxDegree: integerIn(-(2 ** 31), INT32_MAX),
  maxSteps: integerIn(-(2 ** 31), INT32_MAX),
  keepBoundary: ofType('boolean', 'a boolean'),
  mode: 'choice',
  priority: 'choice',
  maxNormalTurn: ofType('number', 'an angle in (0, pi] radians'),
  roundFraction: ofType('number', 'a number in (0, 1]'),
  minVertices: integerIn(0, UINT32_MAX),
  stopFraction: ofType('number', 'a number in [0, 1]'),
  maxError: ofType('number', 'a positive number'),
  maxLevels: (value, name, where) => value === Infinity || integerIn(0, UINT32_MAX - 1)(value, name, where),
};

/**
 * The option checks for one module: `buildHierarchy`, `triangulation` and `round` each take the
 * user's options object and return the full set (defaults filled in), or throw a TypeError /
 * RangeError whose message starts with `where` and names the option.
 */
export function createOptionChecks(Module) {
  const coreDefaults = Object.freeze(Module.defaultOptions());
  const choices = Module.optionChoices();
  for (const name of Object.keys(coreDefaults))
    if (!(name in CORE_TYPES)) throw new Error(`restricted-lod: option '${name}' of the core has no JavaScript type`);

  function checkType(name, value, where) {
    const check = CORE_TYPES[name];
    if (check !== 'choice') return check(value, name, where);
    const allowed = choices[name];
    if (!allowed.includes(value))
      throw new RangeError(
        `${where}: option '${name}' must be ${allowed.map((c) => `'${c}'`).join(' or ')}, got ${describe(value)}`,
      );
  }

  // Merges `options` over the defaults of the named fields, refusing unknown names and bad types.
  function merge(options, fields, where) {
    if (options !== undefined && options !== null && (typeof options !== 'object' || Array.isArray(options)))
      throw new TypeError(`${where}: options must be an object, got ${describe(options)}`);
    const merged = {};
    for (const [name, value] of Object.entries(fields)) merged[name] = value;
    for (const [name, value] of Object.entries(options ?? {})) {
      if (!(name in fields))
        throw new TypeError(`${where}: unknown option '${name}' (known: ${Object.keys(fields).join(', ')})`);
      if (value !== undefined) merged[name] = value;
    }
    return merged;
  }

  // The core's options out of `merged`, type-checked here and range-checked by the core.
  function coreOptions(merged, where, base = coreDefaults) {
    const core = { ...base };
    for (const name of Object.keys(base)) {
      if (!(name in merged)) continue;
      checkType(name, merged[name], where);
      core[name] = merged[name];
    }
    const message = Module.checkOptions(core);
    if (message) throw new RangeError(`${where}: ${message}`);
    return core;
  }

  function checkStride(stride, where) {
    if (stride !== 2 && stride !== 3)
      throw new RangeError(`${where}: option 'stride' must be 2 or 3, got ${describe(stride)}`);
  }

  const HIERARCHY_OWN = {
    stride: 3,
    pinned: undefined,
    pinnedEdges: undefined,
    onProgress: undefined,
    signal: undefined,
  };
  const TRIANGULATION_FIELDS = { stride: 3, keepBoundary: coreDefaults.keepBoundary };
  const ROUND_FIELDS = { maxDegree: coreDefaults.maxDegree, maxSteps: coreDefaults.maxSteps };

  return {
    describe,
    defaults: coreDefaults,

    /** { core, stride, pinned, pinnedEdges, onProgress, signal } for buildHierarchy. */
    buildHierarchy(options, where = 'buildHierarchy') {
      const merged = merge(options, { ...coreDefaults, ...HIERARCHY_OWN }, where);
      checkStride(merged.stride, where);
      if (merged.onProgress !== undefined && typeof merged.onProgress !== 'function')
        throw new TypeError(`${where}: option 'onProgress' must be a function, got ${describe(merged.onProgress)}`);
      if (
        merged.signal !== undefined &&
        !(typeof merged.signal === 'object' && merged.signal !== null && 'aborted' in merged.signal)
      )
        throw new TypeError(`${where}: option 'signal' must be an AbortSignal, got ${describe(merged.signal)}`);
      return {
        core: coreOptions(merged, where),
        stride: merged.stride,
        pinned: merged.pinned,
        pinnedEdges: merged.pinnedEdges,
        onProgress: merged.onProgress,
        signal: merged.signal,
      };
    },

    /** { stride, keepBoundary } for new Triangulation. */
    triangulation(options) {
      const where = 'Triangulation';
      const merged = merge(options, TRIANGULATION_FIELDS, where);
      checkStride(merged.stride, where);
      return { stride: merged.stride, keepBoundary: coreOptions(merged, where).keepBoundary };
    },

    /** The core options of one Triangulation.round. */
    round(options) {
      return coreOptions(merge(options, ROUND_FIELDS, 'round'), 'round');
    },
  };
}
