#pragma once

// The program dump is public (the CLI prints it): see hexamill/gcode/dump.h.
#include "hexamill/gcode/dump.h"
