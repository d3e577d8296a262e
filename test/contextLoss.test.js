// The restore listeners of src/contextLoss.js, without a GPU: order, removal, a function added
// twice, and a listener that throws (the others still run; the first error is rethrown, so the
// browser reports it as an uncaught error of the restore event).
import { expect, test } from 'vitest';
import { createRestoreListeners } from '../src/contextLoss.js';

test('restore listeners run in order, each once per restore, and a throwing one does not stop the rest', () => {
  const l = createRestoreListeners();
  /** @type {string[]} */ const calls = [];
  const a = () => calls.push('a');
  l.add(a);
  const removeB = l.add(() => calls.push('b'));
  l.add(() => { calls.push('throws'); throw new Error('first'); });
  l.add(() => { throw new Error('second'); });
  l.add(a); // the same function again: called again
  removeB();
  removeB(); // removing twice is harmless
  expect(() => l.call()).toThrow('first');
  expect(calls).toEqual(['a', 'throws', 'a']);
  l.clear();
  l.call();
  expect(calls).toEqual(['a', 'throws', 'a']);
  expect(() => l.add(null)).toThrow(new TypeError('onRestored listener=null, must be a function'));
});
