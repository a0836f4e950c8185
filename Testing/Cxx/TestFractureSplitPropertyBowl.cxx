// 1000 random splits (fixed seed) on a TetGen mesh of the bundled bowl.vtp, every invariant
// checked after every split (SplitPropertyTest.h).
#include "SplitPropertyTest.h"

int TestFractureSplitPropertyBowl(int, char*[])
{
  return fracture_test::PropertyTest("bowl", fracture_test::Mesh("bowl.vtp", 2e-3), 1000, 12)
    ? EXIT_SUCCESS
    : EXIT_FAILURE;
}
