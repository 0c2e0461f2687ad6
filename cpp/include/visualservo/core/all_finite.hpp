#pragma once
// all_finite is one of the input checks of core/checks.hpp, where it is declared.

#include "visualservo/core/checks.hpp"
