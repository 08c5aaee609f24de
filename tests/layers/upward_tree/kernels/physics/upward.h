#pragma once
// A fixture for the layer check: the physics core including the command line, two floors up.
#include "host/cli/cli.h"
