/* cmd_sensitivity.c — `lamsa sensitivity` (issue 4; being written). */
#include <stdio.h>

#include "cli/commands.h"

int lsa_cmd_sensitivity(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    fputs("lamsa: 'sensitivity' is not available in this build yet\n", stderr);
    return 2;
}
