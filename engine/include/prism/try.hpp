// Early return on failure for Status and Result expressions, for code that itself
// returns Status or Result (Prism, its tools, a host that likes the style).
#pragma once

#include <utility>

// Returns from the enclosing function when a Status/Result expression failed.
#define PRISM_TRY(expression)                                      \
  do {                                                             \
    if (auto prism_try_status = (expression); !prism_try_status) { \
      return prism_try_status.error();                             \
    }                                                              \
  } while (false)

#define PRISM_CONCAT_INNER(a, b) a##b
#define PRISM_CONCAT(a, b) PRISM_CONCAT_INNER(a, b)

// PRISM_TRY_ASSIGN(auto image, createImage(...)); declares `image` from a Result.
#define PRISM_TRY_ASSIGN(declaration, expression)            \
  auto PRISM_CONCAT(prism_result_, __LINE__) = (expression); \
  if (!PRISM_CONCAT(prism_result_, __LINE__)) {              \
    return PRISM_CONCAT(prism_result_, __LINE__).error();    \
  }                                                          \
  declaration = std::move(PRISM_CONCAT(prism_result_, __LINE__)).value()
