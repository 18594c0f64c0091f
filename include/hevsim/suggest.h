/*
** suggest.h - "did you mean ...?" for a misspelt name: the known name
** nearest to what was typed, by edit distance (Levenshtein: insertions,
** deletions and substitutions of one byte each cost 1; a swap of two
** adjacent bytes costs 1 too, the optimal-string-alignment variant, since
** "mdoe" for "mode" is the commonest slip). Used for options, keys of data
** files and --set, and the names of vehicles, cycles and strategies.
*/
#ifndef HEVSIM_SUGGEST_H
#define HEVSIM_SUGGEST_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The edit distance between a and b (bytes, case-sensitive); words longer
** than HEV_SUGGEST_MAX_LEN bytes count as too far (a large number). */
#define HEV_SUGGEST_MAX_LEN 63
int hev_edit_distance(const char *a, const char *b);

/*
** The name of names[0..n-1] nearest to word, or NULL when none is near
** enough to be a slip: a distance of at most 1 for words up to 4 bytes, 2
** up to 8, else 3, and less than the word's own length (so "x" suggests
** nothing). Ties go to the first in the list. A name equal to word is not
** suggested (NULL): the caller asks about a word that was not found.
*/
const char *hev_suggest(const char *word, const char *const *names, size_t n);

#ifdef __cplusplus
}
#endif

#endif /* HEVSIM_SUGGEST_H */
