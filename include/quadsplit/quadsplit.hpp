#pragma once
/// \file quadsplit.hpp
/// Umbrella header: the whole public API.

#include "quadsplit/check.hpp"
#include "quadsplit/domain.hpp"
#include "quadsplit/errors.hpp"
#include "quadsplit/io.hpp"
#include "quadsplit/json_domain.hpp"
#include "quadsplit/mesh.hpp"
#include "quadsplit/quality.hpp"
