// SPDX-License-Identifier: MIT
#pragma once

// valuefn's loaders return the project's one Result (sim/result); the name stays so that
// `valuefn::Result<T>` and `Result<T>::error(message)` read as before.

#include "sim/result/result.h"

namespace rc2d::valuefn {

using rc2d::Error;
using rc2d::Result;
using rc2d::Status;

}  // namespace rc2d::valuefn
