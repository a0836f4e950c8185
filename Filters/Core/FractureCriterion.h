// Fracture criteria on a symmetric tensor: the value compared with a threshold, and the
// normal of the fracture plane. No VTK; the criterion filter and the simulation call these.
//
// Values (tension positive; s1 >= s2 >= s3 the eigenvalues, v1, v3 their eigenvectors):
//   SeparationTensor   s1 of the separation tensor (threshold: toughness), normal v1
//   MaxPrincipalStress s1 (Rankine; threshold: tensile strength), normal v1;
//                      compression (s1 <= 0) never reaches a positive threshold
//   VonMises           sqrt(((s1-s2)^2 + (s2-s3)^2 + (s3-s1)^2) / 2), normal of the
//                      plane of largest shear, (v1 + v3) / sqrt(2)
//   Tresca             s1 - s3 (twice the largest shear), normal (v1 + v3) / sqrt(2)
//   MohrCoulomb        s1 - (St / Sc) s3 with tensile and compressive strengths St, Sc
//                      (threshold St): fails when s1 / St - s3 / Sc >= 1. Normal in the
//                      v1-v3 plane at the angle 45 deg + phi / 2 from v3, where
//                      sin phi = (Sc - St) / (Sc + St): v1 for St << Sc, as Tresca for St = Sc.
#ifndef fracture_FractureCriterion_h
#define fracture_FractureCriterion_h

#include <cstddef>

namespace fracture
{

enum class Criterion : int
{
  SeparationTensor = 0,
  MaxPrincipalStress = 1,
  VonMises = 2,
  Tresca = 3,
  MohrCoulomb = 4
};

struct CriterionParameters
{
  Criterion Kind = Criterion::SeparationTensor;
  double TensileToCompressive = 0.0; // St / Sc, Mohr-Coulomb only
};

// Evaluate a symmetric tensor `t` (XX, YY, ZZ, XY, YZ, XZ). Writes the unit plane normal.
// Returns the criterion value; NaN when the tensor holds NaN.
double EvaluateCriterion(const double* t, const CriterionParameters& p, double normal[3]);

// The same for `count` consecutive tensors (6 doubles each) into values[i] and normals[3 i],
// with the eigen-decompositions vectorised across tensors (SymmetricEigenBatch).
void EvaluateCriteria(const double* tensors, std::ptrdiff_t count, const CriterionParameters& p,
  double* values, double* normals);

// The orders in which solvers write a symmetric tensor's 6 components.
enum class TensorLayout : int
{
  VTK = 0,    // XX YY ZZ XY YZ XZ (vtkMath; CalculiX's XX YY ZZ XY YZ ZX is the same)
  Abaqus = 1, // S11 S22 S33 S12 S13 S23: XX YY ZZ XY XZ YZ (also Code_Aster's SIXX .. SIYZ)
  Voigt = 2   // XX YY ZZ YZ XZ XY (Voigt notation)
};

// order[k]: the input component that holds VTK's component k (XX YY ZZ XY YZ XZ).
void SymmetricTensorOrder(TensorLayout layout, int order[6]);

// The order from the components' names, when each of the six names ends in a distinct pair of
// axes: x, y, z or 1, 2, 3, any case, after any prefix ("S11", "Sxx", "s_xx", "XX",
// "Stress-ZX"). Returns false (order untouched) otherwise.
bool SymmetricTensorOrderFromNames(const char* const names[6], int order[6]);

// A 9-component row-major tensor as its symmetric part (6 components).
inline void SymmetricPart(const double* full, double* sym)
{
  sym[0] = full[0];
  sym[1] = full[4];
  sym[2] = full[8];
  sym[3] = 0.5 * (full[1] + full[3]);
  sym[4] = 0.5 * (full[5] + full[7]);
  sym[5] = 0.5 * (full[2] + full[6]);
}

}

#endif
