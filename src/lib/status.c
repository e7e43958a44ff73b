/* status.c - names of status codes. */
#include "swarmik/config.h"

const char *swarmik_status_name(swarmik_status status)
{
    switch (status) {
    case SWARMIK_OK: return "ok";
    case SWARMIK_DONE: return "done";
    case SWARMIK_EINVAL: return "invalid argument";
    case SWARMIK_ETOOBIG: return "beyond a compile-time limit";
    case SWARMIK_EBOUNDS: return "lower bound above upper bound";
    case SWARMIK_ENOTFINITE: return "not a finite number";
    }
    return "unknown status";
}
