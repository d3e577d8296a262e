// Precision and bit tricks shared by every program. GLSL ES 3.00 has no bitCount/findLSB.
precision highp float;
precision highp int;
precision highp sampler2D;
precision highp usampler2D;

// Lowest set bit of x (0 when x == 0).
uint clLowestBit(uint x) { return x & (~x + 1u); }

// Index of a single set bit: a power of two converts to float exactly, so its exponent is the
// index. Exact for all 32 bits in all three engines: the list tests and the cross-engine suite
// (test/lists.browser.test.js, test/engines/) read back lists made with it.
int clBitIndex(uint singleBit) { return int((floatBitsToUint(float(singleBit)) >> 23) - 127u); }
