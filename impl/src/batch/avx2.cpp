// quatref::fast batch — the kernels compiled for the avx2 ISA (flags in
// impl/CMakeLists.txt), W = 4 doubles per pack.
#define QUATREF_BATCH_NS avx2
#define QUATREF_BATCH_WIDTH 4
#include "kernels.hpp"
