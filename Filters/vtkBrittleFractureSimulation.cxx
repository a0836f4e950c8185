#include "vtkBrittleFractureSimulation.h"

#include "FractureCrackSurface.h"
#include "FractureDistributed.h"
#include "FractureMaterialProperties.h"
#include "FractureMeshAccess.h"
#include "FractureSimulation.h"
#include "vtkElasticStress.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkBrittleFractureSimulation);

using Id = fracture::FractureSimulation::Id;

struct vtkBrittleFractureSimulation::Internals
{
  struct Frame
  {
    double Time;
    vtkSmartPointer<vtkUnstructuredGrid> Mesh;
    vtkSmartPointer<vtkPolyData> Cracks, Obstacle;
  };
  std::unique_ptr<fracture::FractureSimulation> Simulation;
  vtkMTimeType StartedFor = 0; // the filter's and the input's modification time at the start
  vtkIdType InitialTets = 0;
  std::vector<double> FrameTimes;
  std::vector<Frame> Frames;
  std::string Failure;
  vtkNew<vtkPolyData> LastCracks, LastObstacle;
  // Over the frames so far: the most inverted tets in one frame, how many frames had any,
  // the smallest dihedral angle; the last frame's statistics.
  vtkIdType MaxInvertedTets = 0, FramesWithInvertedTets = 0;
  double MinDihedralAngle = 180.0;
  fracture::FractureSimulation::MeshStatistics Last;
  bool Warned = false; // the run's one warning about inverted tets
  double MaxFragmentPenetration = 0.0, MaxObstaclePenetration = 0.0;
};

namespace
{
vtkSmartPointer<vtkDoubleArray> PointArray(const char* name, const std::vector<double>& values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / 3));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  return array;
}

void AddFieldValue(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fd->AddArray(array);
}
}

//------------------------------------------------------------------------------
vtkBrittleFractureSimulation::vtkBrittleFractureSimulation()
  : Internal(new Internals)
{
  this->SetNumberOfOutputPorts(3);
}

vtkBrittleFractureSimulation::~vtkBrittleFractureSimulation()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkBrittleFractureSimulation::SetLameParameters(double lambda, double mu)
{
  fracture_vtk::SetLameParameters(this, lambda, mu);
}

vtkPolyData* vtkBrittleFractureSimulation::GetCrackSurface()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

vtkPolyData* vtkBrittleFractureSimulation::GetObstacleSurface()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(2));
}

vtkIdType vtkBrittleFractureSimulation::GetNumberOfInitialTets() const
{
  return this->Internal->InitialTets;
}

vtkIdType vtkBrittleFractureSimulation::GetNumberOfSteps() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? static_cast<vtkIdType>(sim->GetNumberOfSteps()) : 0;
}

vtkIdType vtkBrittleFractureSimulation::GetNumberOfFractureEvents() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? static_cast<vtkIdType>(sim->GetNumberOfFractureEvents()) : 0;
}

double vtkBrittleFractureSimulation::GetSimulatedTime() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? sim->GetTime() : 0.0;
}

vtkIdType vtkBrittleFractureSimulation::GetNumberOfSoftenedTets() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? static_cast<vtkIdType>(sim->GetNumberOfSoftenedTets()) : 0;
}

double vtkBrittleFractureSimulation::GetSoftenedVolumeFraction() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? sim->GetSoftenedVolumeFraction() : 0.0;
}

vtkIdType vtkBrittleFractureSimulation::GetNumberOfRemovedTets() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? static_cast<vtkIdType>(sim->GetNumberOfRemovedTets()) : 0;
}

double vtkBrittleFractureSimulation::GetRemovedVolumeFraction() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? sim->GetRemovedVolumeFraction() : 0.0;
}

vtkIdType vtkBrittleFractureSimulation::GetMaxInvertedTets() const
{
  return this->Internal->MaxInvertedTets;
}

double vtkBrittleFractureSimulation::GetMaxFragmentPenetration() const
{
  return this->Internal->MaxFragmentPenetration;
}

double vtkBrittleFractureSimulation::GetMaxObstaclePenetration() const
{
  return this->Internal->MaxObstaclePenetration;
}

double vtkBrittleFractureSimulation::GetMinDihedralAngle() const
{
  return this->Internal->MinDihedralAngle;
}

vtkIdType vtkBrittleFractureSimulation::GetNumberOfFragmentsOnePercent() const
{
  return static_cast<vtkIdType>(this->Internal->Last.FragmentsOnePercent);
}

double vtkBrittleFractureSimulation::GetLargestFragmentFraction() const
{
  return this->Internal->Last.LargestFragmentFraction;
}

double vtkBrittleFractureSimulation::GetMedianTetStep() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? sim->GetMedianTetStep() : 0.0;
}

double vtkBrittleFractureSimulation::GetMinimumTetStep() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? sim->GetMinimumTetStep() : 0.0;
}

vtkIdType vtkBrittleFractureSimulation::GetNumberOfDampingIterations() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? static_cast<vtkIdType>(sim->GetDampingIterations()) : 0;
}

vtkIdType vtkBrittleFractureSimulation::GetMaxStiffTets() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? static_cast<vtkIdType>(sim->GetMaxStiffTets()) : 0;
}

vtkIdType vtkBrittleFractureSimulation::GetNumberOfContactPairSearches() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? static_cast<vtkIdType>(sim->GetContact().GetNumberOfPairSearches()) : 0;
}

vtkIdType vtkBrittleFractureSimulation::GetNumberOfContactPairUpdates() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? static_cast<vtkIdType>(sim->GetContact().GetNumberOfPairUpdates()) : 0;
}

vtkIdType vtkBrittleFractureSimulation::GetNumberOfPinchedNodes() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? static_cast<vtkIdType>(sim->GetNumberOfPinchedNodes()) : 0;
}

int vtkBrittleFractureSimulation::GetNumberOfPhases()
{
  return fracture::FractureSimulation::NumberOfPhases;
}

const char* vtkBrittleFractureSimulation::GetPhaseName(int phase)
{
  return fracture::FractureSimulation::GetPhaseName(phase);
}

double vtkBrittleFractureSimulation::GetPhaseSeconds(int phase) const
{
  const auto& sim = this->Internal->Simulation;
  return sim && phase >= 0 && phase < GetNumberOfPhases() ? sim->GetPhaseSeconds(phase) : 0.0;
}

double vtkBrittleFractureSimulation::GetCurrentTimeStep() const
{
  const auto& sim = this->Internal->Simulation;
  return sim ? sim->GetTimeStep() : 0.0;
}

//------------------------------------------------------------------------------
int vtkBrittleFractureSimulation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkBrittleFractureSimulation::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBrittleFractureSimulation::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  std::vector<double>& times = this->Internal->FrameTimes;
  times.clear();
  if (!(this->EndTime > 0.0) || !(this->FrameInterval > 0.0))
  {
    vtkErrorMacro("EndTime (" << this->EndTime << ") and FrameInterval (" << this->FrameInterval
                              << ") must be positive.");
    return 0;
  }
  const double tolerance = 1e-9 * this->FrameInterval;
  for (long k = 0; k * this->FrameInterval <= this->EndTime + tolerance; ++k)
  {
    times.push_back(k * this->FrameInterval);
  }
  if (times.back() < this->EndTime - tolerance)
  {
    times.push_back(this->EndTime);
  }
  const double range[2] = { 0.0, times.back() };
  for (int port = 0; port < 3; ++port)
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(port);
    outInfo->Set(
      vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

int vtkBrittleFractureSimulation::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The input is the body at rest: it is read once, whatever time is asked of the output.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo)
  {
    inInfo->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  return 1;
}

namespace
{
// The optional per-cell `YoungsModulus`, `PoissonRatio`, `Density` and `Toughness` into the
// settings (they override the filter's parameters), each value checked.
bool ReadCellMaterials(vtkBrittleFractureSimulation* self, vtkUnstructuredGrid* input,
  fracture::SimulationSettings& settings)
{
  // A 1-component cell array by name into `values` (empty when absent), every value tested.
  const vtkIdType cells = input->GetNumberOfCells();
  auto read =
    [&](const char* name, bool (*valid)(double), const char* rule, std::vector<double>& values)
  {
    values.clear();
    vtkDataArray* array = input->GetCellData()->GetArray(name);
    if (!array)
    {
      return true;
    }
    if (array->GetNumberOfComponents() != 1)
    {
      vtkErrorWithObjectMacro(self,
        "The cell array " << name << " has " << array->GetNumberOfComponents()
                          << " components; it needs 1 (one value per tet).");
      return false;
    }
    values.resize(cells);
    for (vtkIdType c = 0; c < cells; ++c)
    {
      values[c] = array->GetComponent(c, 0);
      if (!valid(values[c]))
      {
        vtkErrorWithObjectMacro(self,
          "The cell array " << name << " holds " << values[c] << " at cell " << c
                            << "; every value " << rule << ".");
        return false;
      }
    }
    return true;
  };
  std::vector<double> young, poisson;
  if (!read(
        "YoungsModulus", [](double v) { return v > 0.0 && std::isfinite(v); },
        "must be positive and finite", young) ||
    !read(
      "PoissonRatio", [](double v) { return v > -1.0 && v < 0.5; }, "must lie in (-1, 0.5)",
      poisson) ||
    !read(
      "Density", [](double v) { return v > 0.0 && std::isfinite(v); },
      "must be positive and finite", settings.TetDensities) ||
    !read(
      "Toughness", [](double v) { return v > 0.0; },
      "must be positive (infinity: the tet never breaks)", settings.TetToughnesses))
  {
    return false;
  }
  if (!young.empty() || !poisson.empty())
  {
    const auto material = fracture_vtk::MaterialProperties::Of(self);
    settings.TetMaterials.resize(cells);
    for (vtkIdType c = 0; c < cells; ++c)
    {
      settings.TetMaterials[c] = material.Kernel(young.empty() ? material.YoungsModulus : young[c],
        poisson.empty() ? material.PoissonRatio : poisson[c]);
    }
  }
  return true;
}
}

namespace
{
// The simulation's mesh in its material configuration, with point Displacement, Velocity and
// ReferencePosition.
vtkSmartPointer<vtkUnstructuredGrid> MaterialGrid(const fracture::FractureSimulation& sim)
{
  const fracture::FractureSplit& mesh = sim.GetMesh();
  const std::vector<double>& X = mesh.GetMaterialPoints();
  const std::vector<double>& x = sim.GetWorldPoints();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> materialPoints;
  materialPoints->SetData(PointArray("Points", X));
  grid->SetPoints(materialPoints);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(4 * mesh.GetNumberOfTets());
  std::copy(mesh.GetTets().begin(), mesh.GetTets().end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> cells;
  cells->SetData(4, connectivity);
  grid->SetCells(VTK_TETRA, cells);
  std::vector<double> u(x.size());
  std::transform(x.begin(), x.end(), X.begin(), u.begin(), std::minus<double>());
  grid->GetPointData()->AddArray(PointArray("Displacement", u));
  grid->GetPointData()->AddArray(PointArray("Velocity", sim.GetVelocities()));
  grid->GetPointData()->AddArray(PointArray("ReferencePosition", X));
  return grid;
}

// The crack faces over the world points; a face opened when the last of its points was first
// duplicated.
vtkSmartPointer<vtkPolyData> CrackFaces(
  const fracture::FractureSimulation& sim, vtkPoints* worldPoints)
{
  const fracture::FractureSplit& mesh = sim.GetMesh();
  auto cracks = vtkSmartPointer<vtkPolyData>::New();
  const double now = sim.GetTime();
  fracture_vtk::BuildCrackSurface(
    mesh, worldPoints,
    [&](const Id* face)
    {
      double opened = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k)
      {
        const double t = sim.GetCrackTime(mesh.GetCanonical(face[k]));
        opened = std::isfinite(t) ? std::max(opened, t) : opened;
      }
      return std::isfinite(opened) ? opened : now;
    },
    cracks);
  return cracks;
}

// The spheres' surfaces (the last sphere's: the filter has one obstacle).
vtkSmartPointer<vtkPolyData> ObstacleSurface(const fracture::FractureSimulation& sim)
{
  auto obstacle = vtkSmartPointer<vtkPolyData>::New();
  for (const fracture::RigidSphere& s : sim.GetSpheres())
  {
    vtkNew<vtkSphereSource> ball;
    ball->SetCenter(s.Center[0], s.Center[1], s.Center[2]);
    ball->SetRadius(s.Radius);
    ball->SetThetaResolution(48);
    ball->SetPhiResolution(24);
    ball->Update();
    obstacle->DeepCopy(ball->GetOutput());
  }
  return obstacle;
}
}

//------------------------------------------------------------------------------
bool vtkBrittleFractureSimulation::Start(vtkUnstructuredGrid* input)
{
  Internals& in = *this->Internal;
  in.Simulation.reset();
  in.Frames.clear();
  in.Failure.clear();
  in.MaxInvertedTets = in.FramesWithInvertedTets = 0;
  in.MinDihedralAngle = 180.0;
  in.Warned = false;
  in.MaxFragmentPenetration = in.MaxObstaclePenetration = 0.0;

  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  std::vector<double> material(3 * numberOfPoints);
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    input->GetPoint(p, &material[3 * p]);
  }
  fracture::SimulationSettings settings;
  if (!this->MakeSettings(input, settings))
  {
    return false;
  }
  try
  {
    in.Simulation.reset(new fracture::FractureSimulation(
      std::move(material), fracture_vtk::TetConnectivity(input), settings));
  }
  catch (const std::invalid_argument& e)
  {
    vtkErrorMacro("Cannot simulate this input: " << e.what() << ".");
    return false;
  }
  fracture::FractureSimulation& sim = *in.Simulation;
  sim.SetParallelFor([](Id count, const std::function<void(Id, Id)>& body)
    { vtkSMPTools::For(0, count, [&body](vtkIdType begin, vtkIdType end) { body(begin, end); }); });

  if (!this->ReadPointState(input))
  {
    in.Simulation.reset();
    return false;
  }
  in.InitialTets = input->GetNumberOfCells();
  this->StoreFrame();
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrittleFractureSimulation::MakeSettings(
  vtkUnstructuredGrid* input, fracture::SimulationSettings& settings)
{
  const auto material = fracture_vtk::MaterialProperties::Of(this);
  const std::string problem = material.Problem();
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return false;
  }
  settings.Material = material.Kernel();
  settings.Law = material.Law();
  settings.Density = this->Density;
  settings.Toughness = this->Toughness;
  if (!ReadCellMaterials(this, input, settings))
  {
    return false;
  }
  std::copy(this->Gravity, this->Gravity + 3, settings.Gravity);
  settings.TimeStep = this->TimeStep;
  settings.CourantNumber = this->CourantNumber;
  settings.MinimumStepFraction = this->MinimumStepFraction;
  settings.ImplicitDamping = this->ImplicitDamping;
  settings.ImplicitStiffTets = this->ImplicitStiffTets;
  settings.StiffStepFraction = this->StiffStepFraction;
  settings.DampingTolerance = this->DampingTolerance;
  settings.Ground = this->Ground;
  settings.GroundHeight = this->GroundHeight;
  settings.Friction = this->Friction;
  settings.FragmentContact = this->FragmentContact;
  settings.ContactSeparationSpeed = this->ContactSeparationSpeed;
  settings.MaximumStretch = this->MaximumStretch;
  if (this->Obstacle)
  {
    fracture::RigidSphere sphere;
    std::copy(this->ObstacleCenter, this->ObstacleCenter + 3, sphere.Center);
    std::copy(this->ObstacleVelocity, this->ObstacleVelocity + 3, sphere.Velocity);
    sphere.Radius = this->ObstacleRadius;
    sphere.Mass = this->ObstacleMass;
    settings.Spheres.push_back(sphere);
  }
  settings.Split.SnapDistance = this->SnapDistance;
  settings.Split.SnapAngle = this->SnapAngle;
  settings.Split.MinimumQuality = this->MinimumQuality;
  settings.Split.MinimumSize = this->MinimumSize;
  settings.Split.MaximumSnapDistance = std::max(this->MaximumSnapDistance, this->SnapDistance);
  settings.Split.RefuseScore = this->RefuseScore;
  settings.MaxSplitsPerStep = this->MaxSplitsPerStep;
  settings.MaximumCrackSpeed = this->MaximumCrackSpeed;
  return true;
}

//------------------------------------------------------------------------------
bool vtkBrittleFractureSimulation::ReadPointState(vtkUnstructuredGrid* input)
{
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  fracture::FractureSimulation& sim = *this->Internal->Simulation;
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* velocity = pd->GetArray("Velocity");
  if (velocity && velocity->GetNumberOfComponents() == 3)
  {
    std::vector<double> v(3 * numberOfPoints);
    for (vtkIdType p = 0; p < numberOfPoints; ++p)
    {
      velocity->GetTuple(p, &v[3 * p]);
    }
    if (!std::all_of(v.begin(), v.end(), [](double c) { return std::isfinite(c); }))
    {
      vtkErrorMacro("The point array Velocity holds NaN or infinite values.");
      return false;
    }
    sim.SetVelocities(v);
  }
  else if (velocity)
  {
    vtkWarningMacro("The point array Velocity has " << velocity->GetNumberOfComponents()
                                                    << " components, not 3; it is ignored.");
  }
  vtkDataArray* fixedArray = pd->GetArray("Fixed");
  std::vector<char> fixed(numberOfPoints, 0);
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    fixed[p] = (fixedArray && fixedArray->GetComponent(p, 0) != 0.0) ||
      (this->FixNodesBelow && input->GetPoint(p)[2] <= this->FixedHeight);
  }
  sim.SetFixed(fixed);
  return true;
}

//------------------------------------------------------------------------------
void vtkBrittleFractureSimulation::StoreFrame()
{
  Internals& in = *this->Internal;
  const fracture::FractureSimulation& sim = *in.Simulation;
  const fracture::FractureSplit& mesh = sim.GetMesh();
  const std::vector<double>& x = sim.GetWorldPoints();

  // The mesh in its material configuration with the displacement: vtkElasticStress's input.
  vtkSmartPointer<vtkUnstructuredGrid> grid = MaterialGrid(sim);
  vtkNew<vtkElasticStress> stress;
  stress->SetInputData(grid);
  fracture_vtk::MaterialProperties::Of(this).ApplyTo(stress.Get());
  stress->ComputeDeformationGradientOff();
  stress->ComputeGreenStrainOff();
  stress->ComputePK2StressOff();
  stress->ComputeNodalForcesOff();
  // Inverted tets are counted per frame and reported once at the end of the run, not by a
  // warning per frame.
  vtkNew<vtkCallbackCommand> quiet;
  stress->AddObserver(vtkCommand::WarningEvent, quiet);
  stress->Update();

  Internals::Frame frame;
  frame.Time = in.FrameTimes.at(in.Frames.size());
  frame.Mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  frame.Mesh->ShallowCopy(stress->GetOutput());
  vtkNew<vtkPoints> worldPoints;
  worldPoints->SetData(PointArray("Points", x));
  frame.Mesh->SetPoints(worldPoints);
  std::vector<Id> fragmentOfTet;
  this->NumberOfFragments = mesh.ComputeFragments(fragmentOfTet);
  vtkNew<vtkIdTypeArray> fragment;
  fragment->SetName("FragmentId");
  fragment->SetNumberOfValues(static_cast<vtkIdType>(fragmentOfTet.size()));
  std::copy(fragmentOfTet.begin(), fragmentOfTet.end(), fragment->GetPointer(0));
  frame.Mesh->GetCellData()->AddArray(fragment);
  vtkFieldData* fd = frame.Mesh->GetFieldData();
  AddFieldValue(fd, "SimulationTime", sim.GetTime());
  AddFieldValue(fd, "TimeStep", sim.GetTimeStep());
  AddFieldValue(fd, "FractureEvents", static_cast<double>(sim.GetNumberOfFractureEvents()));
  in.Last = sim.ComputeMeshStatistics(fragmentOfTet, this->NumberOfFragments);
  AddFieldValue(fd, "InvertedTets", static_cast<double>(in.Last.InvertedTets));
  AddFieldValue(fd, "MinDihedralAngle", in.Last.MinDihedralAngle);
  AddFieldValue(fd, "FragmentsOnePercent", static_cast<double>(in.Last.FragmentsOnePercent));
  AddFieldValue(fd, "LargestFragmentFraction", in.Last.LargestFragmentFraction);
  const double pieces = in.Simulation->GetDeepestPenetration(), ball = sim.GetSpherePenetration();
  AddFieldValue(fd, "FragmentPenetration", pieces); // in median surface edges
  AddFieldValue(fd, "ObstaclePenetration", ball);   // in obstacle radii
  in.MaxFragmentPenetration = std::max(in.MaxFragmentPenetration, pieces);
  in.MaxObstaclePenetration = std::max(in.MaxObstaclePenetration, ball);
  in.MaxInvertedTets = std::max<vtkIdType>(in.MaxInvertedTets, in.Last.InvertedTets);
  in.FramesWithInvertedTets += in.Last.InvertedTets > 0 ? 1 : 0;
  in.MinDihedralAngle = std::min(in.MinDihedralAngle, in.Last.MinDihedralAngle);

  frame.Cracks = CrackFaces(sim, worldPoints);
  frame.Obstacle = ObstacleSurface(sim);
  in.Frames.push_back(frame);
  if (this->FileName && *this->FileName)
  {
    this->WriteFrame(in.Frames.size() - 1);
  }
}

//------------------------------------------------------------------------------
bool vtkBrittleFractureSimulation::WriteFrame(std::size_t index)
{
  const std::string pvd = this->FileName;
  const std::string directory = vtksys::SystemTools::GetFilenamePath(pvd);
  const std::string stem = vtksys::SystemTools::GetFilenameWithoutLastExtension(pvd);
  const std::string folder = (directory.empty() ? std::string() : directory + "/") + stem;
  if (!vtksys::SystemTools::MakeDirectory(folder))
  {
    vtkErrorMacro("Cannot create the frame folder " << folder << ".");
    return false;
  }
  const Internals::Frame& frame = this->Internal->Frames[index];
  const std::string number = std::to_string(index);
  auto relative = [&](const std::string& part, const char* extension)
  { return stem + "/" + stem + part + number + extension; };
  auto path = [&](const std::string& file)
  { return directory.empty() ? file : directory + "/" + file; };
  vtkNew<vtkXMLUnstructuredGridWriter> meshWriter;
  meshWriter->SetInputData(frame.Mesh);
  meshWriter->SetFileName(path(relative("_", ".vtu")).c_str());
  vtkNew<vtkXMLPolyDataWriter> crackWriter;
  crackWriter->SetInputData(frame.Cracks);
  crackWriter->SetFileName(path(relative("_cracks_", ".vtp")).c_str());
  vtkNew<vtkXMLPolyDataWriter> obstacleWriter;
  obstacleWriter->SetInputData(frame.Obstacle);
  obstacleWriter->SetFileName(path(relative("_obstacle_", ".vtp")).c_str());
  if (!meshWriter->Write() || !crackWriter->Write() || (this->Obstacle && !obstacleWriter->Write()))
  {
    vtkErrorMacro("Cannot write frame " << index << " into " << folder << ".");
    return false;
  }

  // The index of every frame so far, written beside and then moved over the old one, so
  // that a reader never sees a half-written file.
  vtkNew<vtkXMLDataElement> root;
  root->SetName("VTKFile");
  root->SetAttribute("type", "Collection");
  root->SetAttribute("version", "0.1");
  vtkNew<vtkXMLDataElement> collection;
  collection->SetName("Collection");
  root->AddNestedElement(collection);
  for (std::size_t k = 0; k <= index; ++k)
  {
    const std::string n = std::to_string(k);
    const char* parts[3][2] = { { "_", ".vtu" }, { "_cracks_", ".vtp" }, { "_obstacle_", ".vtp" } };
    for (int part = 0; part < (this->Obstacle ? 3 : 2); ++part)
    {
      vtkNew<vtkXMLDataElement> dataset;
      dataset->SetName("DataSet");
      dataset->SetDoubleAttribute("timestep", this->Internal->Frames[k].Time);
      dataset->SetIntAttribute("part", part);
      dataset->SetAttribute(
        "file", (stem + "/" + stem + parts[part][0] + n + parts[part][1]).c_str());
      collection->AddNestedElement(dataset);
    }
  }
  const std::string temporary = pvd + ".part";
  {
    std::ofstream out(temporary);
    out << "<?xml version=\"1.0\"?>\n";
    root->PrintXML(out, vtkIndent());
    if (!out)
    {
      vtkErrorMacro("Cannot write " << temporary << ".");
      return false;
    }
  }
  if (std::rename(temporary.c_str(), pvd.c_str()) != 0)
  {
    vtkErrorMacro("Cannot move " << temporary << " to " << pvd << ".");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkBrittleFractureSimulation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  Internals& in = *this->Internal;
  // The simulation works on the whole mesh: distributed data must be in one piece (an empty
  // piece of such a run gives an empty output).
  switch (fracture_vtk::CheckWholeTetMesh(this, input, outputVector, "the simulation",
    "The input has no cells: give a tetrahedral mesh of the body (e.g. "
    "vtkTetGenTetrahedralize's output)."))
  {
    case fracture_vtk::WholeTetMesh::Refused:
      return 0;
    case fracture_vtk::WholeTetMesh::Elsewhere:
      return 1;
    case fracture_vtk::WholeTetMesh::Here:
      break;
  }
  const vtkMTimeType key = std::max(this->GetMTime(), input->GetMTime());
  if (!in.Simulation || in.StartedFor != key)
  {
    in.StartedFor = key;
    if (!this->Start(input))
    {
      return 0;
    }
  }

  const std::size_t target = this->RequestedFrame(outputVector);
  if (!this->AdvanceTo(target, input))
  {
    return 0;
  }

  const Internals::Frame& frame = in.Frames[target];
  vtkUnstructuredGrid::GetData(outputVector, 0)->ShallowCopy(frame.Mesh);
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(frame.Cracks);
  vtkPolyData::GetData(outputVector, 2)->ShallowCopy(frame.Obstacle);
  for (int port = 0; port < 3; ++port)
  {
    outputVector->GetInformationObject(port)
      ->Get(vtkDataObject::DATA_OBJECT())
      ->GetInformation()
      ->Set(vtkDataObject::DATA_TIME_STEP(), frame.Time);
  }
  this->NumberOfFragments =
    static_cast<vtkIdType>(frame.Mesh->GetCellData()->GetArray("FragmentId")->GetRange()[1]) + 1;
  if (in.Frames.size() == in.FrameTimes.size() && in.FramesWithInvertedTets > 0 && !in.Warned)
  {
    in.Warned = true;
    vtkWarningMacro(<< in.FramesWithInvertedTets << " of " << in.Frames.size()
                    << " frames have inverted tets (VolumeRatio <= 0), at most "
                    << in.MaxInvertedTets
                    << " in one frame; their stresses are finite but describe "
                       "a non-physical state (field data InvertedTets per frame).");
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
std::size_t vtkBrittleFractureSimulation::RequestedFrame(vtkInformationVector* outputVector) const
{
  // The frame asked for: the last one at or before the requested time (all of them when
  // no time is asked, as from a plain Update()).
  const Internals& in = *this->Internal;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  double requested = in.FrameTimes.back();
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    requested = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  const double tolerance = 1e-9 * this->FrameInterval;
  std::size_t target = 0;
  while (target + 1 < in.FrameTimes.size() && in.FrameTimes[target + 1] <= requested + tolerance)
  {
    ++target;
  }
  return target;
}

//------------------------------------------------------------------------------
bool vtkBrittleFractureSimulation::AdvanceTo(std::size_t target, vtkUnstructuredGrid* input)
{
  // Steps on to the target frame, storing every frame on the way; false (with the error or the
  // abort reported) where it stops short.
  Internals& in = *this->Internal;
  fracture::FractureSimulation& sim = *in.Simulation;
  const double goal = in.FrameTimes[target];
  while (in.Frames.size() <= target)
  {
    if (!in.Failure.empty())
    {
      vtkErrorMacro("The simulation failed before this frame: " << in.Failure);
      return false;
    }
    // A frame is the first state at or after its time (so the last one reaches the end time).
    const double next = in.FrameTimes[in.Frames.size()];
    while (sim.GetTime() < next - 1e-9 * this->FrameInterval)
    {
      const std::string failure = sim.Step();
      if (!failure.empty())
      {
        in.Failure = failure;
        vtkErrorMacro("The simulation blew up at " << failure << ". The " << in.Frames.size()
                                                   << " frames before are kept.");
        return false;
      }
      if (sim.GetNumberOfSteps() % 20 == 0)
      {
        this->UpdateProgress(std::min(1.0, sim.GetTime() / goal));
        if (this->GetAbortExecute())
        {
          vtkWarningMacro("Aborted at t = " << sim.GetTime()
                                            << " s; the frames so far are kept, "
                                               "and the next request goes on from here.");
          // Setting the flag marked the filter modified, and so would VTK's clearing it at
          // the next request: cleared here and the run keyed again, so that the next request
          // goes on instead of starting over.
          this->SetAbortExecute(0);
          in.StartedFor = std::max(this->GetMTime(), input->GetMTime());
          return false;
        }
      }
    }
    this->StoreFrame();
  }

  return true;
}

//------------------------------------------------------------------------------
void vtkBrittleFractureSimulation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  fracture_vtk::MaterialProperties::Of(this).Print(os, indent);
  os << indent << "Density: " << this->Density << "\n";
  os << indent << "Toughness: " << this->Toughness << "\n";
  os << indent << "PaperStrainConvention: " << this->PaperStrainConvention << "\n";
  os << indent << "Gravity: " << this->Gravity[0] << " " << this->Gravity[1] << " "
     << this->Gravity[2] << "\n";
  os << indent << "EndTime: " << this->EndTime << "\n";
  os << indent << "FrameInterval: " << this->FrameInterval << "\n";
  os << indent << "TimeStep: " << this->TimeStep << "\n";
  os << indent << "CourantNumber: " << this->CourantNumber << "\n";
  os << indent << "MinimumStepFraction: " << this->MinimumStepFraction << "\n";
  os << indent << "ImplicitDamping: " << this->ImplicitDamping << "\n";
  os << indent << "ImplicitStiffTets: " << this->ImplicitStiffTets << "\n";
  os << indent << "StiffStepFraction: " << this->StiffStepFraction << "\n";

  os << indent << "FragmentContact: " << this->FragmentContact << "\n";
  os << indent << "ContactSeparationSpeed: " << this->ContactSeparationSpeed << "\n";
  os << indent << "MaximumStretch: " << this->MaximumStretch << "\n";
  os << indent << "DampingTolerance: " << this->DampingTolerance << "\n";
  os << indent << "Ground: " << this->Ground << " at " << this->GroundHeight << ", friction "
     << this->Friction << "\n";
  os << indent << "FixNodesBelow: " << this->FixNodesBelow << " " << this->FixedHeight << "\n";
  os << indent << "Obstacle: " << this->Obstacle << " radius " << this->ObstacleRadius << " mass "
     << this->ObstacleMass << "\n";
  os << indent << "SnapDistance: " << this->SnapDistance << "\n";
  os << indent << "SnapAngle: " << this->SnapAngle << "\n";
  os << indent << "MinimumQuality: " << this->MinimumQuality << "\n";
  os << indent << "MinimumSize: " << this->MinimumSize << "\n";
  os << indent << "MaximumSnapDistance: " << this->MaximumSnapDistance << "\n";
  os << indent << "RefuseScore: " << this->RefuseScore << "\n";
  os << indent << "MaxSplitsPerStep: " << this->MaxSplitsPerStep << "\n";
  os << indent << "MaximumCrackSpeed: " << this->MaximumCrackSpeed << "\n";
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
