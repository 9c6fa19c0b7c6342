/* The ufunc glue of the fast build, module frontwheel._ufuncs_fast (see setup.py). */
#define FW_FAST 1
#include "frontwheel_ufuncs.c"
