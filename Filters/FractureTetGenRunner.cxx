#include "FractureTetGenRunner.h"

#include <tetgen.h>

#include <pthread.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <exception>
#include <new>

namespace
{
// The child's end of the result: set in the child only, read by its terminate handler.
FILE* ChildResultFile = nullptr;

void WriteAll(FILE* f, const void* data, std::size_t bytes)
{
  if (bytes && std::fwrite(data, 1, bytes, f) != bytes)
  {
    _exit(3);
  }
}

[[noreturn]] void ReportTetGenError()
{
  int header[5] = { 2 /* unknown */, 0, 0, 0, 0 };
  try
  {
    throw;
  }
  catch (int code)
  {
    header[0] = code;
  }
  catch (const std::bad_alloc&)
  {
    header[0] = 1;
  }
  catch (...)
  {
  }
  WriteAll(ChildResultFile, header, sizeof(header));
  std::fflush(ChildResultFile);
  _exit(0);
}

struct ChildJob
{
  char* Switches;
  tetgenio* In;
};

extern "C" void* RunTetGenInChild(void* arg)
{
  ChildJob* job = static_cast<ChildJob*>(arg);
  tetgenio out;
  tetrahedralize(job->Switches, job->In, &out);
  const int attributes = out.numberoftetrahedronattributes;
  int header[5] = { 0, out.numberofpoints, out.numberoftetrahedra, out.numberofcorners,
    attributes > 0 ? 1 : 0 };
  WriteAll(ChildResultFile, header, sizeof(header));
  WriteAll(ChildResultFile, out.pointlist, sizeof(double) * 3 * out.numberofpoints);
  WriteAll(ChildResultFile, out.tetrahedronlist,
    sizeof(int) * out.numberofcorners * out.numberoftetrahedra);
  std::vector<int> regions(attributes > 0 ? out.numberoftetrahedra : 0);
  for (std::size_t c = 0; c < regions.size(); ++c)
  {
    regions[c] = static_cast<int>(out.tetrahedronattributelist[c * attributes]);
  }
  WriteAll(ChildResultFile, regions.data(), sizeof(int) * regions.size());
  std::fflush(ChildResultFile);
  _exit(0);
}

template <typename T>
bool ReadAll(FILE* f, std::vector<T>& v, std::size_t count)
{
  v.resize(count);
  return std::fread(v.data(), sizeof(T), count, f) == count;
}
}

namespace fracture_vtk
{
//------------------------------------------------------------------------------
const char* TetGenErrorText(int code)
{
  switch (code)
  {
    case 1:
      return "TetGen ran out of memory; use a coarser mesh (larger MaxVolume)";
    case 2:
      return "TetGen hit an internal error; try other switches or clean the surface";
    case 3:
      return "the surface intersects itself; repair it (e.g. remove overlapping shells "
             "or fix crossing triangles) so that every shell is a simple closed surface";
    case 4:
      return "the surface has a feature smaller than TetGen's tolerance (nearly "
             "coincident points or sliver triangles); clean or remesh the surface";
    case 5:
      return "two facets of the surface are too close to each other; remesh the surface "
             "or enable PreserveSurface";
    case 10:
      return "TetGen rejected the input (check the switches and the surface)";
    default:
      return "TetGen failed";
  }
}

//------------------------------------------------------------------------------
bool RunTetGen(const std::string& switches, tetgenio& in, TetGenResult& result,
  const std::function<bool()>& aborted)
{
  std::vector<char> buffer(switches.begin(), switches.end());
  buffer.push_back('\0');
  FILE* file = std::tmpfile();
  if (!file)
  {
    result.Code = 10;
    return false;
  }
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0)
  {
    ChildResultFile = file;
    std::set_terminate(ReportTetGenError);
    ChildJob job{ buffer.data(), &in };
    pthread_t thread;
    if (pthread_create(&thread, nullptr, RunTetGenInChild, &job) != 0)
    {
      _exit(4);
    }
    pthread_join(thread, nullptr);
    _exit(5);
  }
  int status = 0;
  bool finished = pid < 0;
  while (!finished)
  {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid || (done < 0 && errno != EINTR))
    {
      finished = true;
    }
    else if (aborted())
    {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      std::fclose(file);
      return false;
    }
    else
    {
      usleep(2000);
    }
  }
  bool ok = false;
  if (pid < 0)
  {
    result.Code = 1;
  }
  else if (WIFSIGNALED(status))
  {
    result.Signal = WTERMSIG(status);
  }
  else
  {
    int header[5] = { 2, 0, 0, 0, 0 };
    std::rewind(file);
    if (WEXITSTATUS(status) == 0 && std::fread(header, sizeof(int), 5, file) == 5)
    {
      result.Code = header[0];
      result.Corners = header[3];
      ok = header[0] == 0 && ReadAll(file, result.Points, 3 * std::size_t(header[1])) &&
        ReadAll(file, result.Tets, std::size_t(header[3]) * header[2]) &&
        ReadAll(file, result.Regions, header[4] ? std::size_t(header[2]) : 0);
    }
    else
    {
      result.Code = 2;
    }
  }
  std::fclose(file);
  return ok;
}
}
