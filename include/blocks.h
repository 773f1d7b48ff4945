/* blocks.h: the pure blocks of Taga's diagram, free of ODE, for the unit tests. */
#ifndef TAGA_BLOCKS_H
#define TAGA_BLOCKS_H

#include "cpg.h"
#include "cpg_cvode.h"
#include "feedback.h"
#include "globalstate.h"
#include "ground.h"
#include "torque.h"

#endif
