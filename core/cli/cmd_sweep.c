/* cmd_sweep.c — `lamsa sweep` (issue 4; being written). */
#include <stdio.h>

#include "cli/commands.h"

int lsa_cmd_sweep(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    fputs("lamsa: 'sweep' is not available in this build yet\n", stderr);
    return 2;
}
