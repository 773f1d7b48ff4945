/* sim.h: the simulation: the run state (run.h) created from the model, and one step.
 *
 * One physics step (sim_step), in the order of Taga's block diagram (thesis Fig. 3.1-3.2):
 *   1. sense:      segment angles and angular velocities (filtered, eq. 3.2), foot contacts and
 *                  ground forces of the last step, global angle (eq. 4.1) and states (eq. 4.3/4.4)
 *   2. neural:     sensory input S_i, then the rhythm generator over N sub-steps (eq. 2.1, 3.1)
 *   3. torques:    rhythmic force controller + impedance controller + passive limits (eq. 2.3)
 *   4. forces:     gravity (world or per body, eq. 4.2), start-up corrections, scheduled forces
 *   5. ground:     temporary contact joints from the collision report, or Taga's springs
 *   6. ODE step, then ground forces read back, the angular velocity filter, events, outcome.
 * ODE must be initialised (dInitODE2) once by the process before the first sim_create.
 */
#ifndef TAGA_SIM_H
#define TAGA_SIM_H

#include "run.h"

/* Build the ODE world from the model. Returns NULL with err on an inconsistent model (e.g. a
 * segment not connected to the root). The model must outlive the run. */
tg_sim *sim_create(const tg_params *model, tg_registry *reg, yt_error *err);
void sim_destroy(tg_sim *s);
/* One physics step. Returns 0 to go on, 1 when the run is over (fell long enough, exploded). */
int sim_step(tg_sim *s);
/* Before the first step: the blocks of step 1 to 3 (sense, S, f(u), muscles, joint torques)
 * evaluated at the initial state without stepping, for `run --dump`. sim_step recomputes the
 * same, so the run is unchanged. */
void sim_evaluate(tg_sim *s);

#endif
