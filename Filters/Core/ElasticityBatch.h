// Elasticity for a batch of tets at once, vectorised across the tets:
// every quantity is stored lane by lane (structure of arrays), and one loop over the lanes,
// free of branches, evaluates the whole chain (reference shape, F, strain, stresses, the
// closed-form eigen-decomposition of the Cauchy stress, the tensile/compressive nodal forces)
// in SIMD registers. Lanes whose Cauchy stress has (nearly) repeated eigenvalues, where the
// closed form loses its eigenvectors, are redone with the scalar EvaluateTet, so results
// match it everywhere. No VTK here: GatherTets packs a mesh's tets into a batch and
// AddLaneForces adds a lane's nodal forces to the mesh's sums; vtkElasticStress only moves its
// arrays in and out.
#ifndef fracture_ElasticityBatch_h
#define fracture_ElasticityBatch_h

#include "Elasticity.h"

#include <cstdint>

namespace fracture
{

// Lanes per batch: one AVX-512 register of doubles (two AVX2 registers).
constexpr int TetBatchWidth = 8;

enum TetBatchStatus : int
{
  TetEvaluated = 0,
  TetDegenerateReference = 1, // reference volume below 1e-12 of the cube of its edges
  TetInvertedReference = 2    // negative reference volume in VTK's vertex order
};

struct TetBatch
{
  static constexpr int W = TetBatchWidth;
  // Input, per vertex k and coordinate i: Reference[k][i][lane] (X), World[k][i][lane]
  // (x = X + u), Velocity[k][i][lane] (read only when damped), and the material.
  alignas(64) double Reference[4][3][W];
  alignas(64) double World[4][3][W];
  alignas(64) double Velocity[4][3][W];
  alignas(64) double Lambda[W];
  alignas(64) double Mu[W];
  alignas(64) double Phi[W];
  alignas(64) double Psi[W];

  // Output. Full tensors row-major, symmetric ones XX, YY, ZZ, XY, YZ, XZ.
  alignas(64) double F[9][W];
  alignas(64) double GreenStrain[6][W];
  alignas(64) double PK2[6][W];
  alignas(64) double Cauchy[6][W];
  alignas(64) double Principal[3][W]; // descending
  alignas(64) double Direction[3][W]; // unit eigenvector of the largest
  alignas(64) double J[W];            // det F
  alignas(64) double Volume[W];       // reference volume
  alignas(64) double Tensile[4][3][W];
  alignas(64) double Compressive[4][3][W];
  alignas(64) double MDifference[4][6][W]; // m(f+) - m(f-) per vertex, when asked for
  alignas(64) int Status[W];               // TetBatchStatus; other outputs undefined unless 0
};

// Evaluates the first `count` lanes (count <= TetBatchWidth; the rest are ignored) of `batch`
// with `law`, plus the strain-rate damping when `damped`; also m(f+) - m(f-) per vertex when
// `mDifference` (the separation tensor's sums). St. Venant-Kirchhoff runs vectorised; the
// other laws (and St. Venant-Kirchhoff lanes with repeated principal stresses) run the scalar
// EvaluateTet lane by lane.
void EvaluateBatch(TetBatch& batch, int count, MaterialLaw law, bool damped, bool mDifference);

// A mesh of linear tets on flat arrays, as GatherTets reads it: 4 point ids per tet (TId: the
// caller's index type), the reference points X, the displacements U (world x = X + u) and the
// velocities V (3 per point; V may be null), and the tets' materials.
template <typename TId>
struct TetMeshArrays
{
  const TId* Tets = nullptr;
  const double* X = nullptr;
  const double* U = nullptr;
  const double* V = nullptr;
  CellMaterials Materials;

  // Whether the batches evaluate the strain-rate damping: velocities and a damping to apply.
  bool Damped() const
  {
    return this->V && (this->Materials.Uniform.Phi != 0.0 || this->Materials.Uniform.Psi != 0.0);
  }
};

// Gathers tets first .. first + count - 1 (count <= TetBatchWidth) into lanes 0 .. count - 1
// of `batch`: reference and world positions, the velocities when `damped`, and each tet's
// material (CellMaterials::At). goodMaterial[l] is false where the tet's own E and nu make no
// material; its lane then gets the uniform material, and its results are not to be used.
template <typename TId>
void GatherTets(const TetMeshArrays<TId>& mesh, std::int64_t first, int count, bool damped,
  TetBatch& batch, bool* goodMaterial)
{
  for (int l = 0; l < count; ++l)
  {
    const std::int64_t c = first + l;
    const TId* ids = mesh.Tets + 4 * c;
    for (int k = 0; k < 4; ++k)
    {
      const double* X = mesh.X + 3 * ids[k];
      const double* u = mesh.U + 3 * ids[k];
      for (int i = 0; i < 3; ++i)
      {
        batch.Reference[k][i][l] = X[i];
        batch.World[k][i][l] = X[i] + u[i];
      }
      if (damped)
      {
        const double* v = mesh.V + 3 * ids[k];
        for (int i = 0; i < 3; ++i)
        {
          batch.Velocity[k][i][l] = v[i];
        }
      }
    }
    ElasticMaterial m = mesh.Materials.Uniform;
    goodMaterial[l] = mesh.Materials.At(c, m);
    batch.Lambda[l] = m.Lambda;
    batch.Mu[l] = m.Mu;
    batch.Phi[l] = m.Phi;
    batch.Psi[l] = m.Psi;
  }
}

// Adds lane l's nodal forces to the sums at the points `ids` of its tet: tensile and
// compressive (3 per point), and m(f+) - m(f-) (6 per point) unless mDifference is null.
template <typename TId>
void AddLaneForces(const TetBatch& batch, int l, const TId* ids, double* tensile,
  double* compressive, double* mDifference)
{
  for (int k = 0; k < 4; ++k)
  {
    const std::int64_t p = ids[k];
    for (int i = 0; i < 3; ++i)
    {
      tensile[3 * p + i] += batch.Tensile[k][i][l];
      compressive[3 * p + i] += batch.Compressive[k][i][l];
    }
    if (mDifference)
    {
      for (int i = 0; i < 6; ++i)
      {
        mDifference[6 * p + i] += batch.MDifference[k][i][l];
      }
    }
  }
}

// Symmetric 3x3 tensors, lane by lane, and their eigen-decomposition.
struct EigenBatch
{
  static constexpr int W = TetBatchWidth;
  alignas(64) double Tensor[6][W];   // input: XX, YY, ZZ, XY, YZ, XZ
  alignas(64) double Values[3][W];   // eigenvalues, descending
  alignas(64) double Largest[3][W];  // unit eigenvector of the largest
  alignas(64) double Smallest[3][W]; // unit eigenvector of the smallest, orthogonal to it
};

// The eigen-decomposition of the first `count` lanes of finite tensors, as SymmetricEigen:
// in closed form, vectorised, and with SymmetricEigen itself for (nearly) repeated
// eigenvalues.
void SymmetricEigenBatch(EigenBatch& batch, int count);

}

#endif
