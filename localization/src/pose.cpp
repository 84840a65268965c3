#include "cmcl/localization/pose.hpp"
