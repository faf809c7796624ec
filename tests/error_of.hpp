#pragma once
// The exception a test expects: error_of<E>(f) calls f and returns the
// what() and value() of the E it throws; no exception, or another type, is a
// test failure (and returns empty strings).
#include <gtest/gtest.h>

#include <exception>
#include <string>
#include <utility>

namespace test_util {

struct Thrown {
  std::string what, value;
};

template <class E, class F>
Thrown error_of(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const E& e) {
    return {e.what(), e.value()};
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
    return {};
  }
  ADD_FAILURE() << "no exception";
  return {};
}

}  // namespace test_util
