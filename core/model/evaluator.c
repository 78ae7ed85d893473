/* evaluator.c — libmatheval calls under one lock; see evaluator.h. */
#include "evaluator.h"

#include <matheval.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;

void *lsa_evaluator_create(const char *text)
{
    size_t n = strlen(text) + 1;
    char *copy = malloc(n); /* evaluator_create takes a char * */
    if (!copy)
        return NULL;
    memcpy(copy, text, n);
    pthread_mutex_lock(&lock);
    void *evaluator = evaluator_create(copy);
    pthread_mutex_unlock(&lock);
    free(copy);
    return evaluator;
}

double lsa_evaluator_evaluate(void *evaluator, int n, char **names,
                              double *values)
{
    pthread_mutex_lock(&lock);
    double v = evaluator_evaluate(evaluator, n, names, values);
    pthread_mutex_unlock(&lock);
    return v;
}

void lsa_evaluator_destroy(void *evaluator)
{
    if (!evaluator)
        return;
    pthread_mutex_lock(&lock);
    evaluator_destroy(evaluator);
    pthread_mutex_unlock(&lock);
}
