/* version.h: the program version; the build adds the hash of the sources and of the build's
 * identity (Makefile). */
#ifndef TAGA_VERSION_H
#define TAGA_VERSION_H
#ifndef TAGA_VERSION
#define TAGA_VERSION "0.1.0"
#endif
#ifndef TAGA_ODE_VERSION
#define TAGA_ODE_VERSION "?"
#endif
#ifndef TAGA_SUNDIALS_VERSION
#define TAGA_SUNDIALS_VERSION "?"
#endif
/* The build's identity: the compiler and its version, the flags, ODE's and SUNDIALS' versions
 * (the Makefile's BUILD_TEXT), whose hash ends TAGA_VERSION. */
#ifndef TAGA_BUILD
#define TAGA_BUILD "?"
#endif
#endif
