// A box of nx * ny * nz cubes of edge h (corner at the origin), each cut into 6 tets along
// its diagonal (0,0,0) -> (1,1,1): the Kuhn subdivision, conforming everywhere.
#ifndef fracture_KuhnBox_h
#define fracture_KuhnBox_h

#include <cstdint>
#include <utility>
#include <vector>

namespace fracture_test
{
struct KuhnBox
{
  int Nx, Ny, Nz;
  double H;
  std::vector<double> Points; // xyz per point
  std::vector<std::int64_t> Tets;

  KuhnBox(int nx, int ny, int nz, double h = 1.0)
    : Nx(nx)
    , Ny(ny)
    , Nz(nz)
    , H(h)
  {
    for (int k = 0; k <= nz; ++k)
    {
      for (int j = 0; j <= ny; ++j)
      {
        for (int i = 0; i <= nx; ++i)
        {
          this->Points.insert(this->Points.end(), { h * i, h * j, h * k });
        }
      }
    }
    const int permutations[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 },
      { 2, 0, 1 }, { 2, 1, 0 } };
    for (int k = 0; k < nz; ++k)
    {
      for (int j = 0; j < ny; ++j)
      {
        for (int i = 0; i < nx; ++i)
        {
          for (const auto& p : permutations)
          {
            int c[3] = { i, j, k };
            std::int64_t v[4];
            v[0] = this->Node(c[0], c[1], c[2]);
            for (int s = 0; s < 3; ++s)
            {
              ++c[p[s]];
              v[s + 1] = this->Node(c[0], c[1], c[2]);
            }
            // Odd permutations give negative volume: swap two vertices.
            const bool odd =
              (p[0] == 0 && p[1] == 2) || (p[0] == 1 && p[1] == 0) || (p[0] == 2 && p[1] == 1);
            if (odd)
            {
              std::swap(v[2], v[3]);
            }
            this->Tets.insert(this->Tets.end(), v, v + 4);
          }
        }
      }
    }
  }

  std::int64_t Node(int i, int j, int k) const
  {
    return i + (this->Nx + 1) * (j + (this->Ny + 1) * static_cast<std::int64_t>(k));
  }
};
}

#endif
