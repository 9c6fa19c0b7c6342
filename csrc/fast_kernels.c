/* The opt-in fast build: the generated kernels compiled with FW_FAST (see setup.py). */
#define FW_FAST 1
#include "frontwheel_kernels.c"
