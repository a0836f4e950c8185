// The material block of the filters that take a material (vtkElasticStress and
// vtkBrittleFractureSimulation): Young's modulus and Poisson's ratio (or the Lame parameters),
// the law, the damping phi and psi, and the paper's strain convention. Each filter declares the
// properties in its own header (vtkSetMacro: the Python wrapping and the ParaView XML call
// them); this block holds their values for one execution, checks them and converts them to the
// kernel's material (fracture::ElasticMaterial, fracture::MaterialLaw), so that both filters
// read, check and convert them the same way. Not wrapped, not installed.
#ifndef FractureMaterialProperties_h
#define FractureMaterialProperties_h

#include "Elasticity.h"       // fracture::ElasticMaterial, MaterialLaw, MaterialFromYoungPoisson
#include "vtkElasticStress.h" // the wrapped constants vtkElasticStress::MaterialLaws
#include "vtkIndent.h"

#include <ostream>
#include <string>

namespace fracture_vtk
{

// The wrapped constants (the XML and Python use them) are the kernel's laws, value for value:
// MaterialProperties::Law() casts one to the other.
static_assert(static_cast<int>(fracture::MaterialLaw::StVenantKirchhoff) ==
    vtkElasticStress::ST_VENANT_KIRCHHOFF,
  "vtkElasticStress::ST_VENANT_KIRCHHOFF differs from fracture::MaterialLaw::StVenantKirchhoff");
static_assert(static_cast<int>(fracture::MaterialLaw::Linear) == vtkElasticStress::LINEAR,
  "vtkElasticStress::LINEAR differs from fracture::MaterialLaw::Linear");
static_assert(static_cast<int>(fracture::MaterialLaw::Corotated) == vtkElasticStress::COROTATED,
  "vtkElasticStress::COROTATED differs from fracture::MaterialLaw::Corotated");

struct MaterialProperties
{
  double YoungsModulus = 1e9;
  double PoissonRatio = 0.3;
  int MaterialLaw = vtkElasticStress::ST_VENANT_KIRCHHOFF;
  double DampingPhi = 0.0;
  double DampingPsi = 0.0;
  bool PaperStrainConvention = false;

  // A filter's block, read through its getters (both filters have the same ones).
  template <typename Filter>
  static MaterialProperties Of(Filter* filter)
  {
    return { filter->GetYoungsModulus(), filter->GetPoissonRatio(), filter->GetMaterialLaw(),
      filter->GetDampingPhi(), filter->GetDampingPsi(), filter->GetPaperStrainConvention() };
  }

  // Sets the block on a filter through its setters.
  template <typename Filter>
  void ApplyTo(Filter* filter) const
  {
    filter->SetYoungsModulus(this->YoungsModulus);
    filter->SetPoissonRatio(this->PoissonRatio);
    filter->SetMaterialLaw(this->MaterialLaw);
    filter->SetDampingPhi(this->DampingPhi);
    filter->SetDampingPsi(this->DampingPsi);
    filter->SetPaperStrainConvention(this->PaperStrainConvention);
  }

  // What is wrong with E and nu and what they must be, ready for vtkErrorMacro; empty when
  // they make a material (E > 0, nu in (-1, 0.5)).
  std::string Problem() const
  {
    return fracture::MaterialProblem(this->YoungsModulus, this->PoissonRatio);
  }

  // The kernel's material, damping included: from the block's E and nu, or from a cell's own.
  fracture::ElasticMaterial Kernel() const
  {
    return this->Kernel(this->YoungsModulus, this->PoissonRatio);
  }
  fracture::ElasticMaterial Kernel(double youngsModulus, double poissonRatio) const
  {
    fracture::ElasticMaterial m = fracture::MaterialFromYoungPoisson(youngsModulus, poissonRatio);
    m.Phi = this->DampingPhi;
    m.Psi = this->DampingPsi;
    return m;
  }

  // The kernel's materials of a mesh's cells: the block's, with E and nu overridden by the
  // per-cell arrays where given (null: none).
  fracture::CellMaterials Cells(
    const double* cellYoungsModulus, const double* cellPoissonRatio) const
  {
    return { this->YoungsModulus, this->PoissonRatio, cellYoungsModulus, cellPoissonRatio,
      this->Kernel() };
  }

  fracture::MaterialLaw Law() const
  {
    return static_cast<fracture::MaterialLaw>(this->MaterialLaw);
  }

  // The factor on the reported strain: 2 in the paper's convention (F^T F - I), else 1.
  double StrainScale() const { return this->PaperStrainConvention ? 2.0 : 1.0; }

  // PrintSelf's lines of the moduli, the law and the damping.
  void Print(std::ostream& os, vtkIndent indent) const
  {
    os << indent << "YoungsModulus: " << this->YoungsModulus << "\n";
    os << indent << "PoissonRatio: " << this->PoissonRatio << "\n";
    os << indent << "MaterialLaw: " << this->MaterialLaw << "\n";
    os << indent << "DampingPhi: " << this->DampingPhi << "\n";
    os << indent << "DampingPsi: " << this->DampingPsi << "\n";
  }
};

// SetLameParameters of either filter: E = mu (3 lambda + 2 mu) / (lambda + mu) and
// nu = lambda / (2 (lambda + mu)) through its setters.
template <typename Filter>
void SetLameParameters(Filter* filter, double lambda, double mu)
{
  double youngsModulus, poissonRatio;
  fracture::YoungPoissonFromLame(lambda, mu, youngsModulus, poissonRatio);
  filter->SetYoungsModulus(youngsModulus);
  filter->SetPoissonRatio(poissonRatio);
}

}

#endif
