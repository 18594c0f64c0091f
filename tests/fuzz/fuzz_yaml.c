/*
** fuzz_yaml.c - libFuzzer harness for the YAML loaders: any input is checked
** as `hevsim check` checks a file (hev_check_text), which dispatches on its
** `kind:` to the vehicle reader or any component reader. The text is named
** as a file in data/vehicles/, so its references (engine: ../engines/...)
** resolve to the shipped files and the readers go deep. The contract under
** test: never a crash, a hang, a leak or undefined behaviour, and every
** failure comes with a message.
*/
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "hevsim/check.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    hev_error err;
    hev_status s = hev_check_text(HEV_DATA_DIR "/vehicles/fuzz.yaml", (const char *)data, size,
                                  &err);
    if (s != HEV_OK && (err.status != s || !err.message[0]))
        abort(); /* a failure without its message */
    return 0;
}
