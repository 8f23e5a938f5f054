// Umbrella header: the whole header-only core.
#pragma once

#include "wmr/asmc.hpp"
#include "wmr/closed_loop.hpp"
#include "wmr/control_output.hpp"
#include "wmr/disturbance.hpp"
#include "wmr/feedback_linearization.hpp"
#include "wmr/metrics.hpp"
#include "wmr/plant.hpp"
#include "wmr/random.hpp"
#include "wmr/rk4.hpp"
#include "wmr/robot_parameters.hpp"
#include "wmr/slip.hpp"
#include "wmr/srwnn.hpp"
#include "wmr/status.hpp"
#include "wmr/tracking.hpp"
#include "wmr/trajectory.hpp"
#include "wmr/types.hpp"
