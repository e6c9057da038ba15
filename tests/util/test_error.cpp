#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "garst/util/error.hpp"

namespace garst {
namespace {

ErrorKind kind_thrown(ErrorKind kind) {
  try {
    throw_error(kind, "what");
  } catch (const std::exception& e) {
    return error_kind(e);
  }
  return ErrorKind::internal;
}

TEST(ErrorKinds, EachKindIsThrownAndRecognisedAsItself) {
  for (const ErrorKind k :
       {ErrorKind::bad_input, ErrorKind::refused, ErrorKind::interrupted, ErrorKind::internal})
    EXPECT_EQ(kind_thrown(k), k);
  EXPECT_EQ(error_kind(std::logic_error("a bug")), ErrorKind::internal);
  EXPECT_EQ(error_kind(std::bad_alloc()), ErrorKind::internal);
}

TEST(ErrorKinds, ARefusalIsAlsoBadInputToWhoeverCatchesThat) {
  // Code written before refusals had their own kind (catch InputError) still catches them.
  EXPECT_THROW(throw_error(ErrorKind::refused, "exact: instance out of reach"), InputError);
}

TEST(ErrorKinds, TheExitStatusesOfDocsCli) {  // docs/cli.md#exit-status
  EXPECT_EQ(exit_status(ErrorKind::bad_input), 2);
  EXPECT_EQ(exit_status(ErrorKind::refused), 3);
  EXPECT_EQ(exit_status(ErrorKind::interrupted), 130);
  EXPECT_EQ(exit_status(ErrorKind::internal), 1);
}

TEST(ErrorKinds, TheMessageIsKept) {
  try {
    throw_error(ErrorKind::refused, "montecarlo: would take 3 years");
  } catch (const RefusedError& e) {
    EXPECT_EQ(std::string(e.what()), "montecarlo: would take 3 years");
  }
}

}  // namespace
}  // namespace garst
