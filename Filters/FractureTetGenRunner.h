// TetGen run in a child process (RunTetGen), so that an error inside TetGen neither crashes
// nor ends the caller, and an abort can stop it. No VTK here: the caller says how to poll
// its abort flag.
#ifndef FractureTetGenRunner_h
#define FractureTetGenRunner_h

#include <functional>
#include <string>
#include <vector>

class tetgenio;

namespace fracture_vtk
{
// What TetGen made, copied out of its tetgenio.
struct TetGenResult
{
  int Code = 0;   // TetGen's error code (its `throw`), 0 on success
  int Signal = 0; // the signal that ended TetGen's process, if any
  int Corners = 4;
  std::vector<double> Points;
  std::vector<int> Tets;
  std::vector<int> Regions; // first tet attribute, when TetGen wrote one
};

// TetGen ends with `throw code` when built as a library; say what each code means.
const char* TetGenErrorText(int code);

// TetGen 1.5.0 cannot report an error safely: terminatetetgen() frees the mesh and throws,
// and the unwinding destructor of the same mesh frees it again, so catching the error
// crashes the process. TetGen therefore runs in a forked child, on a thread of its own so
// that no handler exists anywhere on its stack: an error then calls std::terminate without
// unwinding, and the terminate handler reports the code. The parent waits (polling
// `aborted`, killing the child when it returns true) and reads the mesh back from a
// temporary file. False when TetGen failed (result.Code or result.Signal says how) or was
// aborted.
bool RunTetGen(const std::string& switches, tetgenio& in, TetGenResult& result,
  const std::function<bool()>& aborted);
}

#endif
