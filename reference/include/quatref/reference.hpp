// quatref reference — everything. See reference/CONVENTIONS.md and ERRATA.md.
#pragma once

#include "reference/algebra.hpp"
#include "reference/conventions.hpp"
#include "reference/davenport.hpp"
#include "reference/error_quaternion.hpp"
#include "reference/euler.hpp"
#include "reference/exp_log.hpp"
#include "reference/kinematics.hpp"
#include "reference/matrix_to_quaternion.hpp"
#include "reference/parameters.hpp"
#include "reference/rotation.hpp"
#include "reference/scalar.hpp"
