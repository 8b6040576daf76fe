// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — basic types.
#pragma once

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "froth/Constants.h"

namespace froth {

typedef double Scalar;
typedef Eigen::Vector3d Vec3;
typedef Eigen::Matrix3d Mat3;
/// Unique, never-reused bubble identifier (kept through restarts).
typedef std::uint64_t BubbleId;
/// Opaque per-bubble integer owned by the caller (the function object stores
/// the mesh cell there); the core only carries it along.
typedef std::int64_t Hint;

/// Classes of method.md §4.
enum class BubbleClass : std::uint8_t { liquid = 0, surface = 1, air = 2 };

/// Why a bubble left the foam.
enum class Removal : std::uint8_t { burst, merged, left, killed };

const char* toString(BubbleClass c);

/// Bad input: the message names the parameter and the reason; parameter()
/// is that name ("dragCoefficient"; empty where the input is not one
/// parameter), so that a caller can say which of its own keywords set it.
class InvalidInput : public std::invalid_argument
{
public:
    explicit InvalidInput(const std::string& what) : std::invalid_argument(what) {}
    InvalidInput(const std::string& parameter, const std::string& what)
        : std::invalid_argument(what), parameter_(parameter) {}
    const std::string& parameter() const { return parameter_; }

private:
    std::string parameter_;
};

} // namespace froth
