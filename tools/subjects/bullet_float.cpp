// The built-in subject "bullet-float": Bullet 3.24's LinearMath in Debian's
// default build, btScalar = float (no BT_USE_DOUBLE_PRECISION). The adapter is
// bullet.cpp's, compiled here a second time (see its header for the operations,
// the convention and the namespace that keeps the two builds apart): double
// inputs are converted to float, float results back to double. It is expected
// to fail the double budgets of the vectors (float vectors will judge it).
#define QUATREF_BULLET_FLOAT 1
#include "bullet.cpp"
