// 1000 random splits (fixed seed) on a TetGen mesh of the bundled sphere.vtp, every invariant
// checked after every split (SplitPropertyTest.h).
#include "SplitPropertyTest.h"

int TestFractureSplitPropertySphere(int, char*[])
{
  return fracture_test::PropertyTest("sphere", fracture_test::Mesh("sphere.vtp", 2e-3), 1000, 11)
    ? EXIT_SUCCESS
    : EXIT_FAILURE;
}
