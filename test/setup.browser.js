// Runs around every browser test file: free the WebGL contexts each test made.
import { afterEach } from 'vitest';
import { freeContexts } from './helpers/gpu.js';

afterEach(() => freeContexts());
