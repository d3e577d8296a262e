// Cluster records (passes/layout.js): a cluster's record is the texel of its slot in every layer
// of an RGBA32UI array texture, CL_RECORD_LAYERS layers, read as one run of uints (uint u is
// channel u % 4 of layer u / 4). uint 0 is the cluster's light count (it may exceed the capacity,
// clCapacity(): overflow); light index k is the low (even k) or high (odd k) 16 bits of uint
// CL_RECORD_HEADER_UINTS + k / 2. A tile's clusters fill a band two texels high, slots j and
// j + 1 one above the other: slot j of tile t is texel
//   ((t % tilesPerRow) * columns + j / 2, 2 * (t / tilesPerRow) + j % 2),  columns = ceil(slices / 2),
// so that the compaction pass draws whole 2x2 pixel quads of neighbouring clusters (a band one
// texel high leaves half of every quad to helper invocations).
uniform ivec4 clRecordLayout; // tiles per row, columns per tile, capacity (indices a record holds), 0

// Indices a record holds: a uniform, so that the capacity can grow with the scene without a
// new shader.
int clCapacity() { return clRecordLayout.z; }

ivec2 clRecordTexel(int tile, int slot) {
  return ivec2((tile % clRecordLayout.x) * clRecordLayout.y + (slot >> 1), 2 * (tile / clRecordLayout.x) + (slot & 1));
}

// Which uint of the record holds index k.
int clRecordUint(int k) { return CL_RECORD_HEADER_UINTS + (k >> 1); }

// Index k out of the uint that holds it.
int clRecordIndexOf(uint v, int k) { return int((k & 1) == 0 ? (v & 0xFFFFu) : (v >> 16)); }

// The uint value that puts light i at index k (OR it into uint clRecordUint(k)).
uint clRecordBits(int i, int k) { return uint(i) << uint(16 * (k & 1)); }
