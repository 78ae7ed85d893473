/* cmd_plot.c — `lamsa plot` (issue 4; being written). */
#include <stdio.h>

#include "cli/commands.h"

int lsa_cmd_plot(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    fputs("lamsa: 'plot' is not available in this build yet\n", stderr);
    return 2;
}
