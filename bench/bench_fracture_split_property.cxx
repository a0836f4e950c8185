// The long run of the split property test: 10,000 random splits (fixed seed) on TetGen
// meshes of the bundled sphere and bowl, every invariant checked after every split. Nodes
// get split again and again here (each several times), and nested bisections shrink tets
// geometrically, so the volume floor is 1e-12 of the initial smallest tet instead of the
// suite's 1e-6; the run prints the smallest ratio it saw.
//
//   build/bin/FractureBenchFractureSplitProperty [SPLITS]
#include "SplitPropertyTest.h"

#include <chrono>
#include <cstdlib>

int main(int argc, char* argv[])
{
  const int splits = argc > 1 ? std::atoi(argv[1]) : 10000;
  bool ok = true;
  for (const char* surface : { "sphere.vtp", "bowl.vtp" })
  {
    const auto start = std::chrono::steady_clock::now();
    ok &=
      fracture_test::PropertyTest(surface, fracture_test::Mesh(surface, 2e-3), splits, 7, 1e-12);
    std::cout << "  "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
              << " s\n";
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
