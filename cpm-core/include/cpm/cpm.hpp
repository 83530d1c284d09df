// cpm-core: everything (Continuum Particle Model, docs/model.md sections 3-9).
#pragma once

#include "cpm/cell_statistics.hpp"
#include "cpm/collision.hpp"
#include "cpm/dissipation.hpp"
#include "cpm/drag.hpp"
#include "cpm/grid.hpp"
#include "cpm/integrator.hpp"
#include "cpm/mapping.hpp"
#include "cpm/packing.hpp"
#include "cpm/stepper.hpp"
#include "cpm/stress.hpp"
#include "cpm/surface_walls.hpp"
#include "cpm/views.hpp"
#include "cpm/walls.hpp"
