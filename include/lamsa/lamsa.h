/* lamsa/lamsa.h — public API of liblamsa (placeholder; filled in by the core). */
#ifndef LAMSA_LAMSA_H
#define LAMSA_LAMSA_H
#include "lamsa/plugin.h"
#endif
