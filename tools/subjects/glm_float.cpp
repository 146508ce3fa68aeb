// The built-in subject "glm-float": glm 0.9.9's default glm::quat (float),
// through glm.cpp's adapter compiled a second time (see its header): double
// inputs converted to float, float results back to double. It declares
// binary32 and is judged by the binary32 vectors (vectors/README.md).
#define QUATREF_GLM_FLOAT 1
#include "glm.cpp"
