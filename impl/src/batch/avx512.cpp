// quatref::fast batch — the kernels compiled for the avx512 ISA (flags in
// impl/CMakeLists.txt), W = 8 doubles per pack.
#define QUATREF_BATCH_NS avx512
#define QUATREF_BATCH_WIDTH 8
#include "kernels.hpp"
