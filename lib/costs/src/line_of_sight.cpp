// line_of_sight and line_of_sight_with_gradient are inline in the header (the planner's hot loop).
#include "formbench/costs/line_of_sight.hpp"
