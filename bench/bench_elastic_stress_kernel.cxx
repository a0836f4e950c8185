// Where vtkElasticStress's time goes, per tet, without VTK: EvaluateTet (F, strain, PK2, P,
// Cauchy, principal stresses and directions, the tensile/compressive nodal forces) and the
// closed-form SymmetricEigen inside it, and the vectorised EvaluateBatch on one thread and on
// two (each on its own half: the speed-up two cores give a compute-bound kernel), on 200,000
// mildly deformed tets in memory, best of 3.
//
//     build/bin/FractureBenchElasticStressKernel
#include "Elasticity.h"
#include "ElasticityBatch.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <thread>
#include <vector>

using namespace fracture;

int main()
{
  const int n = 200000;
  std::mt19937 random(1);
  std::uniform_real_distribution<double> noise(-1e-3, 1e-3);
  const double unit[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  std::vector<double> X(12 * n), x(12 * n);
  for (int i = 0; i < 12 * n; ++i)
  {
    X[i] = unit[(i % 12) / 3][i % 3] + 10.0 * noise(random); // shapes vary by 1 %
    x[i] = X[i] * (1.0 + noise(random)) + noise(random);     // strains of 1e-3
  }
  std::vector<Matrix3> DmInverse(n);
  std::vector<double> volume(n);
  for (int t = 0; t < n; ++t)
  {
    const double* Xt = &X[12 * t];
    ReferenceShape(Xt, Xt + 3, Xt + 6, Xt + 9, DmInverse[t], volume[t]);
  }
  const ElasticMaterial material = MaterialFromYoungPoisson(70e9, 0.22);
  using Clock = std::chrono::steady_clock;
  auto nanoseconds = [n](Clock::time_point a, Clock::time_point b)
  { return std::chrono::duration<double, std::nano>(b - a).count() / n; };
  double evaluate = 1e300, eigen = 1e300, batched = 1e300, twoThreads = 1e300, sink = 0.0;
  // EvaluateBatch over tets [from, to), gathered 8 at a time as vtkElasticStress does.
  auto evaluateBatches = [&](int from, int to)
  {
    TetBatch batch;
    double checksum = 0.0;
    for (int t0 = from; t0 < to; t0 += TetBatchWidth)
    {
      const int count = std::min(TetBatchWidth, to - t0);
      for (int l = 0; l < count; ++l)
      {
        for (int k = 0; k < 4; ++k)
        {
          for (int i = 0; i < 3; ++i)
          {
            batch.Reference[k][i][l] = X[12 * (t0 + l) + 3 * k + i];
            batch.World[k][i][l] = x[12 * (t0 + l) + 3 * k + i];
          }
        }
        batch.Lambda[l] = material.Lambda;
        batch.Mu[l] = material.Mu;
      }
      EvaluateBatch(batch, count, MaterialLaw::StVenantKirchhoff, false, true);
      checksum += batch.Tensile[0][0][0] + batch.Principal[0][0];
    }
    return checksum;
  };
  for (int run = 0; run < 3; ++run)
  {
    TetStress s;
    const Clock::time_point t0 = Clock::now();
    for (int t = 0; t < n; ++t)
    {
      const double* xt = &x[12 * t];
      const double* corners[4] = { xt, xt + 3, xt + 6, xt + 9 };
      EvaluateTet(
        DmInverse[t], volume[t], corners, nullptr, material, MaterialLaw::StVenantKirchhoff, s);
      sink += s.Tensile(0, 0) + s.Principal(0);
    }
    const Clock::time_point t1 = Clock::now();
    for (int t = 0; t < n; ++t)
    {
      Vector3 values;
      Matrix3 vectors;
      SymmetricEigen(LoadSymmetric(&x[12 * t]), values, vectors); // well-separated eigenvalues
      sink += values(0);
    }
    const Clock::time_point t2 = Clock::now();
    sink += evaluateBatches(0, n);
    const Clock::time_point t3 = Clock::now();
    // The same split between two threads, each on its own half: what two cores give this
    // compute-bound kernel when nothing is shared.
    double halves[2];
    std::thread other([&] { halves[1] = evaluateBatches(n / 2, n); });
    halves[0] = evaluateBatches(0, n / 2);
    other.join();
    const Clock::time_point t4 = Clock::now();
    sink += halves[0] + halves[1];
    evaluate = std::min(evaluate, nanoseconds(t0, t1));
    eigen = std::min(eigen, nanoseconds(t1, t2));
    batched = std::min(batched, nanoseconds(t2, t3));
    twoThreads = std::min(twoThreads, nanoseconds(t3, t4));
  }
  std::printf("EvaluateTet (StVK, no damping): %.0f ns per tet, of which SymmetricEigen %.0f ns "
              "(%d tets, 1 thread, best of 3; checksum %.3g)\n",
    evaluate, eigen, n, sink);
  std::printf("EvaluateBatch (StVK, %d lanes, reference shape and m(f+) - m(f-) included): "
              "%.0f ns per tet\n",
    TetBatchWidth, batched);
  std::printf("EvaluateBatch on 2 threads, each on its own half: %.0f ns per tet of wall time "
              "(%.2fx one thread)\n",
    twoThreads, batched / twoThreads);
  std::printf(
    "for comparison, the 12 M tets/s target of vtkElasticStress is 83 ns per tet in all\n");
  return 0;
}
