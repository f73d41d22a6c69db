/* Negative control for the no_alloc check: imports malloc, free and printf. */
#include <stdio.h>
#include <stdlib.h>

int cpg_no_alloc_probe(int n);

int cpg_no_alloc_probe(int n)
{
    char *p = malloc((size_t)n + 1u);
    int r = printf("%d\n", n);
    free(p);
    return r;
}
