/* test_main.c: runs every C unit test (make test-c). */
#include <ode/ode.h>
#include <stdio.h>

#include "check.h"

int check_failures = 0, check_count = 0;

void run_test(const char *name, test_fn fn)
{
    int before = check_failures;
    fn();
    printf("%-40s %s\n", name, check_failures == before ? "ok" : "FAILED");
}

void tests_cpg(void);
void tests_ground(void);
void tests_global(void);
void tests_tables(void);
void tests_published(void);
void tests_parser(void);
void tests_cvode(void);
void tests_hardening(void);
void tests_measures(void);
void tests_limit_cycle(void);
void tests_grow(void);
void tests_ynum(void);
void tests_fmtg(void);
void tests_snapio(void);
void tests_state(void);

int main(void)
{
    dInitODE2(0); /* once for the process, as taga's main does */
    tests_cpg();
    tests_ground();
    tests_global();
    tests_tables();
    tests_published();
    tests_parser();
    tests_cvode();
    tests_hardening();
    tests_measures();
    tests_limit_cycle();
    tests_grow();
    tests_fmtg();
    tests_ynum();
    tests_snapio();
    tests_state();
    dCloseODE();
    printf("%d checks, %d failed\n", check_count, check_failures);
    return check_failures ? 1 : 0;
}
