/* body.h: the musculo-skeletal system in ODE (body.c). */
#ifndef TAGA_BODY_H
#define TAGA_BODY_H

#include "run.h"

int body_build(tg_sim *s, yt_error *err);
void body_read(tg_sim *s);
void body_point(const tg_sim *s, int seg, double frac, double out[2]);
void body_point_vel(const tg_sim *s, int seg, double frac, double out[2]);
/* The same for a point that may sit off the segment's axis (contact points, feet). */
void body_point_at(const tg_sim *s, const tg_point *pt, double out[2]);
void body_point_at_vel(const tg_sim *s, const tg_point *pt, double out[2]);
void body_gravity(tg_sim *s);
void body_project(tg_sim *s);
void body_set_planar_rotation(dBodyID b, const double cs[2]);
void body_apply_joint_torques(tg_sim *s);
void body_cog(const tg_sim *s, double cog[2], double cogv[2]);

#endif
