/* ground.h: foot-ground interaction (ground.c): ODE contact joints or Taga's springs. */
#ifndef TAGA_GROUND_H
#define TAGA_GROUND_H

struct tg_sim;

/* Before the ODE step: this step's contacts (or spring forces) from the bodies' positions. */
void ground_before_step(struct tg_sim *s);
/* After it: the forces the contacts made (s->rec), the contact joints removed. */
void ground_after_step(struct tg_sim *s);
/* The vertical ground force on each foot (N, right then left) in the last step. */
void ground_foot_load(const struct tg_sim *s, double load[2]);
/* Contact softness: ERP = h k / (h k + b), CFM = 1 / (h k + b). */
void contact_erp_cfm(double h, double k, double b, double *erp, double *cfm);

#endif
