// Cluster records (passes/layout.js): RGBA32UI texels, CL_RECORD_TEXELS per cluster. uint 0 is
// the cluster's light count (it may exceed CL_CAPACITY: overflow); light index k is the low
// (even k) or high (odd k) 16 bits of uint CL_RECORD_HEADER_UINTS + k / 2.

// Which uint of the record holds index k.
int clRecordUint(int k) { return CL_RECORD_HEADER_UINTS + (k >> 1); }

// Index k out of the uint that holds it.
int clRecordIndexOf(uint v, int k) { return int((k & 1) == 0 ? (v & 0xFFFFu) : (v >> 16)); }

// The uint value that puts light i at index k (OR it into uint clRecordUint(k)).
uint clRecordBits(int i, int k) { return uint(i) << uint(16 * (k & 1)); }
