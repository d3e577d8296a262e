// All input checks live here (regl's check.js idea): one place that decides what is allowed,
// and messages of the form "<what>=<bad value>, must be <allowed>".

/** @param {unknown} v @returns {string} */
export function show(v) {
  if (typeof v === 'number') return Object.is(v, -0) ? '-0' : String(v);
  if (typeof v === 'string') return JSON.stringify(v);
  if (v === null || v === undefined) return String(v);
  if (ArrayBuffer.isView(v)) return `${v.constructor.name}(${/** @type {any} */ (v).length})`;
  if (Array.isArray(v)) return v.length <= 8 ? `[${v.map(show).join(', ')}]` : `Array(${v.length})`;
  if (typeof v === 'object') return Object.prototype.toString.call(v);
  return String(v);
}

/**
 * Integer in [min, max].
 * @param {string} name @param {unknown} v @param {number} min @param {number} max
 * @returns {number}
 */
export function int(name, v, min, max) {
  if (typeof v !== 'number' || !Number.isInteger(v) || v < min || v > max) {
    throw new RangeError(`${name}=${show(v)}, must be an integer in ${min}..${max}`);
  }
  return v;
}

/**
 * 'auto' or an integer in [min, max].
 * @param {string} name @param {unknown} v @param {number} min @param {number} max
 * @returns {number | 'auto'}
 */
export function intOrAuto(name, v, min, max) {
  if (v === 'auto') return 'auto';
  if (typeof v !== 'number' || !Number.isInteger(v) || v < min || v > max) {
    throw new RangeError(`${name}=${show(v)}, must be "auto" or an integer in ${min}..${max}`);
  }
  return v;
}

/**
 * Finite number in [min, max] (either bound may be open with the flags). An infinite bound is
 * no bound: the message then says "> min" or "<= max", since Infinity itself is never allowed.
 * @param {string} name @param {unknown} v @param {number} min @param {number} max
 * @param {{minOpen?: boolean, maxOpen?: boolean}} [open]
 * @returns {number}
 */
export function num(name, v, min = -Infinity, max = Infinity, open = {}) {
  const ok = typeof v === 'number' && Number.isFinite(v) &&
    (open.minOpen ? v > min : v >= min) && (open.maxOpen ? v < max : v <= max);
  if (!ok) throw new RangeError(`${name}=${show(v)}, must be ${allowedNumbers(min, max, open)}`);
  return v;
}

/** "a finite number > 0", "a finite number in [0, 1]": what num() allows, in words. @param {number} min @param {number} max @param {{minOpen?: boolean, maxOpen?: boolean}} open */
function allowedNumbers(min, max, open) {
  const lower = `${open.minOpen ? '>' : '>='} ${show(min)}`, upper = `${open.maxOpen ? '<' : '<='} ${show(max)}`;
  if (min === -Infinity && max === Infinity) return 'a finite number';
  if (max === Infinity) return `a finite number ${lower}`;
  if (min === -Infinity) return `a finite number ${upper}`;
  return `a finite number in ${open.minOpen ? '(' : '['}${show(min)}, ${show(max)}${open.maxOpen ? ')' : ']'}`;
}

/**
 * Array-like of `n` finite numbers.
 * @param {string} name @param {unknown} v @param {number} n
 * @returns {ArrayLike<number>}
 */
export function vec(name, v, n) {
  const a = /** @type {ArrayLike<number>} */ (v);
  if (!(Array.isArray(v) || ArrayBuffer.isView(v)) || a.length !== n) {
    throw new TypeError(`${name}=${show(v)}, must be an array of ${n} finite numbers`);
  }
  for (let i = 0; i < n; i++) {
    if (typeof a[i] !== 'number' || !Number.isFinite(a[i])) {
      throw new RangeError(`${name}[${i}]=${show(a[i])}, must be a finite number`);
    }
  }
  return a;
}

/**
 * One of a fixed set of strings.
 * @template {string} T
 * @param {string} name @param {unknown} v @param {readonly T[]} allowed
 * @returns {T}
 */
export function oneOf(name, v, allowed) {
  if (!allowed.includes(/** @type {T} */ (v))) {
    throw new RangeError(`${name}=${show(v)}, must be one of ${allowed.map((a) => JSON.stringify(a)).join(', ')}`);
  }
  return /** @type {T} */ (v);
}

/**
 * Merge user options over defaults; unknown keys are rejected by name.
 * @template {Record<string, unknown>} D
 * @param {string} what @param {unknown} user @param {D} defaults
 * @returns {D}
 */
export function options(what, user, defaults) {
  if (user === undefined || user === null) return { ...defaults };
  if (typeof user !== 'object' || Array.isArray(user)) {
    throw new TypeError(`${what} options=${show(user)}, must be a plain object`);
  }
  for (const k of Object.keys(user)) {
    if (!Object.prototype.hasOwnProperty.call(defaults, k)) {
      throw new TypeError(`${what}: unknown option "${k}", allowed: ${Object.keys(defaults).join(', ')}`);
    }
  }
  const out = { ...defaults };
  for (const [k, v] of Object.entries(user)) if (v !== undefined) /** @type {any} */ (out)[k] = v;
  return out;
}

/**
 * A boolean.
 * @param {string} name @param {unknown} v
 * @returns {boolean}
 */
export function bool(name, v) {
  if (typeof v !== 'boolean') throw new TypeError(`${name}=${show(v)}, must be true or false`);
  return v;
}
