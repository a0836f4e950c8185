// Minimal checks for the kernel unit tests: count failures, print each, exit non-zero.
#ifndef fracture_KernelTest_h
#define fracture_KernelTest_h

#include <cmath>
#include <iostream>

namespace fracture_test
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}
}

#define FRACTURE_CHECK(condition)                                                                  \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #condition << std::endl;      \
      ++fracture_test::Failures();                                                                 \
    }                                                                                              \
  } while (false)

#define FRACTURE_CHECK_NEAR(a, b, tolerance)                                                       \
  do                                                                                               \
  {                                                                                                \
    const double fracture_a = (a), fracture_b = (b);                                               \
    if (!(std::abs(fracture_a - fracture_b) <= (tolerance)))                                       \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": " #a " = " << fracture_a << " but " #b        \
                << " = " << fracture_b << " (tolerance " << (tolerance) << ")" << std::endl;       \
      ++fracture_test::Failures();                                                                 \
    }                                                                                              \
  } while (false)

#define FRACTURE_TEST_RESULT() (fracture_test::Failures() == 0 ? 0 : 1)

#endif
