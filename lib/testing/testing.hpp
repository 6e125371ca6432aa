// Test helpers: tests that need a data file skip (with the reason) when it is absent; temporary
// directories; the message of an expected InputError.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/datadir.hpp"
#include "core/error.hpp"

namespace graceloop::test {

/// The data directory the tests use (GRACELOOP_DATA or ../shared/data).
const DataDir& data();
/// A fresh empty temporary directory for one test, removed at exit of the process.
std::filesystem::path temp_dir(const std::string& name);
/// Source tree root (for configs/ in tests).
std::filesystem::path source_dir();

/// The message of the InputError that `f()` throws; empty when it throws none.
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace graceloop::test

/// Skips the current test when the data file (relative to the data directory) is missing.
#define GRACELOOP_REQUIRE_DATA(relative)                                                         \
  do {                                                                                           \
    if (!::graceloop::test::data().has(relative))                                             \
      GTEST_SKIP() << "data file " << (relative) << " not in " << ::graceloop::test::data().root() \
                   << " (tools/fetch-data gets it)";                                             \
  } while (0)
