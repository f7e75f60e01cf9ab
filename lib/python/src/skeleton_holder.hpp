// Python holds skeletons by shared pointer; the C++ side takes them as pointers to const
// (trackers and the service share them, immutable).
#pragma once

#include <memory>

#include "hriprox/skeleton.hpp"

namespace hriprox::python {
using SkeletonPtr = std::shared_ptr<Skeleton>;
}
