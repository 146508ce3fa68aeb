// quatref::fast batch — the kernels compiled for the portable ISA (flags in
// impl/CMakeLists.txt), W = 2 doubles per pack.
#define QUATREF_BATCH_NS portable
#define QUATREF_BATCH_WIDTH 2
#include "kernels.hpp"
