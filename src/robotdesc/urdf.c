/* urdf.c - a URDF's kinematic chain as a swarmik robot (see urdf.h). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "output.h"
#include "report.h"
#include "robotparts.h"
#include "urdf.h"

#if !defined(SWARMIK_URDF) || SWARMIK_URDF

#include <expat.h>

#define URDF_MAX_ITEMS 100000 /* links or joints in one file */
#define URDF_HUGE 1e6         /* beyond this, a number in an origin, axis or limit is refused */

enum { J_FIXED, J_REVOLUTE, J_CONTINUOUS, J_PRISMATIC, J_FLOATING, J_PLANAR, J_UNKNOWN };
static const char *const type_name[] = {"fixed", "revolute", "continuous", "prismatic",
                                        "floating", "planar"};

typedef struct u_link {
    char *name;
    long line;
    int parent;    /* index of the joint whose child this is, or -1 */
    int nchildren; /* joints whose parent this is */
} u_link;

typedef struct u_joint {
    char *name, *parent, *child;
    long line, limit_line, axis_line;
    int type, mimic, has_limit, has_parent, has_child;
    double xyz[3], rpy[3], axis[3], lower, upper, velocity;
    int parent_link, child_link;
} u_joint;

/* One <collision> of a link: its origin and geometry. */
typedef struct u_coll {
    int link, kind; /* kind: a cli_shape_kind, or -1 before its <geometry> names one */
    long line;
    double xyz[3], rpy[3], dims[3];
} u_coll;

typedef struct u_doc {
    XML_Parser parser;
    const char *name;
    FILE *msg;
    int depth, robot_seen, bad, oom;
    long robot_line;
    long line0; /* lines skipped before the bytes the parser sees */
    int in_joint; /* index of the <joint> being read, or -1 */
    int in_link;  /* a <link> is being read */
    int in_coll;  /* index of the <collision> being read, or -1 */
    int want_colls; /* read <collision> elements (robotparts.h) */
    u_link *links;
    u_joint *joints;
    u_coll *colls;
    int nlinks, njoints, caplinks, capjoints, ncolls, capcolls;
} u_doc;

static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d != NULL)
        memcpy(d, s, n);
    return d;
}

static long cur_line(const u_doc *doc)
{
    return doc->line0 + (long)XML_GetCurrentLineNumber(doc->parser);
}

/* Report at the current line and stop the parser: the first error is the one. */
static void fail_here(u_doc *doc, const char *what, const char *detail)
{
    if (!doc->bad)
        cli_report(doc->msg, doc->name, cur_line(doc), "%s%s", what, detail);
    doc->bad = 1;
    XML_StopParser(doc->parser, XML_FALSE);
}

static const char *attr(const char **atts, const char *key)
{
    int i;
    for (i = 0; atts[i] != NULL; i += 2)
        if (strcmp(atts[i], key) == 0)
            return atts[i + 1];
    return NULL;
}

/* n numbers separated by blanks, each finite and within URDF_HUGE; 0 or -1 after a message. */
static int parse_numbers(u_doc *doc, const char *element, const char *key, const char *text,
                         double v[], int n)
{
    char msg[160];
    const char *s = text;
    int k;
    for (k = 0; k < n; k++) {
        char *end;
        while (*s == ' ' || *s == '\t' || *s == '\n' || *s == '\r')
            s++;
        if (*s == '\0')
            break;
        v[k] = strtod(s, &end);
        if (end == s)
            break;
        if (!isfinite(v[k]) || fabs(v[k]) > URDF_HUGE) {
            snprintf(msg, sizeof msg, "<%s %s=\"%.60s\">: %s", element, key, text,
                     isfinite(v[k]) ? "a number beyond 1e6" : "not a finite number");
            fail_here(doc, msg, "");
            return -1;
        }
        s = end;
        if (k + 1 < n && *s != ' ' && *s != '\t' && *s != '\n' && *s != '\r') {
            k++;
            break;
        }
    }
    while (*s == ' ' || *s == '\t' || *s == '\n' || *s == '\r')
        s++;
    if (k != n || *s != '\0') {
        snprintf(msg, sizeof msg, "<%s %s=\"%.60s\">: expected %d number%s", element, key, text, n,
                 n > 1 ? "s separated by blanks" : "");
        fail_here(doc, msg, "");
        return -1;
    }
    return 0;
}

static int grow(u_doc *doc, void **arr, int *cap, int count, size_t size)
{
    void *p;
    int ncap;
    if (count < *cap)
        return 0;
    if (count >= URDF_MAX_ITEMS) {
        fail_here(doc, "more than 100000 links or joints", "");
        return -1;
    }
    ncap = *cap == 0 ? 16 : 2 * *cap;
    p = realloc(*arr, (size_t)ncap * size);
    if (p == NULL) {
        doc->oom = 1;
        fail_here(doc, "out of memory", "");
        return -1;
    }
    *arr = p;
    *cap = ncap;
    return 0;
}

static void start_link(u_doc *doc, const char **atts)
{
    const char *name = attr(atts, "name");
    u_link *l;
    if (name == NULL) {
        fail_here(doc, "<link> without a name", "");
        return;
    }
    if (grow(doc, (void **)&doc->links, &doc->caplinks, doc->nlinks, sizeof *doc->links) != 0)
        return;
    l = &doc->links[doc->nlinks];
    l->name = dup_str(name);
    if (l->name == NULL) {
        doc->oom = 1;
        fail_here(doc, "out of memory", "");
        return;
    }
    l->line = cur_line(doc);
    l->parent = -1;
    l->nchildren = 0;
    doc->nlinks++;
}

static int joint_type(const char *t)
{
    int k;
    for (k = 0; k < J_UNKNOWN; k++)
        if (strcmp(t, type_name[k]) == 0)
            return k;
    return J_UNKNOWN;
}

static void start_joint(u_doc *doc, const char **atts)
{
    const char *name = attr(atts, "name"), *type = attr(atts, "type");
    u_joint *j;
    if (name == NULL || type == NULL) {
        fail_here(doc, "<joint> needs a name and a type", "");
        return;
    }
    if (joint_type(type) == J_UNKNOWN) {
        fail_here(doc, "unknown joint type ", type);
        return;
    }
    if (grow(doc, (void **)&doc->joints, &doc->capjoints, doc->njoints, sizeof *doc->joints) != 0)
        return;
    j = &doc->joints[doc->njoints];
    memset(j, 0, sizeof *j);
    j->name = dup_str(name);
    if (j->name == NULL) {
        doc->oom = 1;
        fail_here(doc, "out of memory", "");
        return;
    }
    j->line = cur_line(doc);
    j->type = joint_type(type);
    j->axis[0] = 1; /* URDF's default axis */
    j->parent_link = j->child_link = -1;
    doc->in_joint = doc->njoints++;
}

/* parent / child: <parent link="NAME"/> */
static void joint_link(u_doc *doc, const char *el, const char **atts, char **slot, int *has)
{
    const char *link = attr(atts, "link");
    if (link == NULL) {
        fail_here(doc, el, ": the link attribute is missing");
        return;
    }
    if (*has) {
        fail_here(doc, el, ": given twice in one joint");
        return;
    }
    *slot = dup_str(link);
    if (*slot == NULL) {
        doc->oom = 1;
        fail_here(doc, "out of memory", "");
        return;
    }
    *has = 1;
}

/*
 * A <limit velocity>: used only by timed paths, so an unusable one (not a
 * number, not > 0, beyond URDF_HUGE) is read as none stated, 0, never as a
 * fault of the chain.
 */
static double velocity_value(const char *text)
{
    char *end;
    double v = strtod(text, &end);
    while (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r')
        end++;
    return end != text && *end == '\0' && v > 0 && v <= URDF_HUGE ? v : 0;
}

static void joint_child_element(u_doc *doc, const char *el, const char **atts)
{
    u_joint *j = &doc->joints[doc->in_joint];
    const char *v;
    if (strcmp(el, "parent") == 0) {
        joint_link(doc, "<parent>", atts, &j->parent, &j->has_parent);
    } else if (strcmp(el, "child") == 0) {
        joint_link(doc, "<child>", atts, &j->child, &j->has_child);
    } else if (strcmp(el, "origin") == 0) {
        if ((v = attr(atts, "xyz")) != NULL && parse_numbers(doc, "origin", "xyz", v, j->xyz, 3) != 0)
            return;
        if ((v = attr(atts, "rpy")) != NULL)
            (void)parse_numbers(doc, "origin", "rpy", v, j->rpy, 3);
    } else if (strcmp(el, "axis") == 0) {
        j->axis_line = cur_line(doc);
        if ((v = attr(atts, "xyz")) != NULL)
            (void)parse_numbers(doc, "axis", "xyz", v, j->axis, 3);
    } else if (strcmp(el, "limit") == 0) {
        j->has_limit = 1;
        j->limit_line = cur_line(doc);
        if ((v = attr(atts, "lower")) != NULL && parse_numbers(doc, "limit", "lower", v, &j->lower, 1) != 0)
            return;
        if ((v = attr(atts, "upper")) != NULL)
            (void)parse_numbers(doc, "limit", "upper", v, &j->upper, 1);
        if ((v = attr(atts, "velocity")) != NULL)
            j->velocity = velocity_value(v);
    } else if (strcmp(el, "mimic") == 0) {
        j->mimic = 1;
    }
}

/* A shape's size attribute: n numbers, each >= 0; 0 or -1 after a message. */
static int shape_dims(u_doc *doc, const char *el, const char **atts, const char *key, double v[], int n)
{
    const char *text = attr(atts, key);
    char what[160];
    int k;
    if (text == NULL) {
        snprintf(what, sizeof what, "<%s>: the %s attribute is missing", el, key);
        fail_here(doc, what, "");
        return -1;
    }
    if (parse_numbers(doc, el, key, text, v, n) != 0)
        return -1;
    for (k = 0; k < n; k++)
        if (v[k] < 0) {
            snprintf(what, sizeof what, "<%s %s=\"%.60s\">: a negative %s", el, key, text, key);
            fail_here(doc, what, "");
            return -1;
        }
    return 0;
}

/* <sphere radius>, <box size>, <cylinder radius length>, <capsule radius length>, <mesh> */
static void collision_shape(u_doc *doc, u_coll *c, const char *el, const char **atts)
{
    static const char *const shapes[] = {"sphere", "box", "cylinder", "capsule", "mesh"};
    int k;
    for (k = 0; k < 5; k++)
        if (strcmp(el, shapes[k]) == 0)
            break;
    if (k == 5)
        return;
    c->kind = k;
    if (k == CLI_SHAPE_BOX)
        (void)shape_dims(doc, el, atts, "size", c->dims, 3);
    else if (k != CLI_SHAPE_MESH && shape_dims(doc, el, atts, "radius", c->dims, 1) == 0 &&
             k != CLI_SHAPE_SPHERE)
        (void)shape_dims(doc, el, atts, "length", &c->dims[1], 1);
}

/* Inside a <link>: <collision> (3), its <origin> and <geometry> (4), the shape (5). */
static void collision_element(u_doc *doc, const char *el, const char **atts)
{
    u_coll *c;
    const char *v;
    if (doc->depth == 3) {
        if (strcmp(el, "collision") != 0)
            return;
        if (grow(doc, (void **)&doc->colls, &doc->capcolls, doc->ncolls, sizeof *doc->colls) != 0)
            return;
        c = &doc->colls[doc->ncolls];
        memset(c, 0, sizeof *c);
        c->link = doc->nlinks - 1;
        c->kind = -1;
        c->line = cur_line(doc);
        doc->in_coll = doc->ncolls++;
        return;
    }
    if (doc->in_coll < 0)
        return;
    c = &doc->colls[doc->in_coll];
    if (doc->depth == 4 && strcmp(el, "origin") == 0) {
        if ((v = attr(atts, "xyz")) != NULL && parse_numbers(doc, "origin", "xyz", v, c->xyz, 3) != 0)
            return;
        if ((v = attr(atts, "rpy")) != NULL)
            (void)parse_numbers(doc, "origin", "rpy", v, c->rpy, 3);
    } else if (doc->depth == 5) {
        collision_shape(doc, c, el, atts);
    }
}

static void XMLCALL on_start(void *ud, const XML_Char *el, const XML_Char **atts)
{
    u_doc *doc = (u_doc *)ud;
    doc->depth++;
    if (doc->bad)
        return;
    if (doc->depth == 1) {
        if (strcmp(el, "robot") != 0)
            fail_here(doc, "the root element is not <robot>: not a URDF", "");
        doc->robot_seen = 1;
        doc->robot_line = cur_line(doc);
    } else if (doc->depth == 2 && strcmp(el, "link") == 0) {
        start_link(doc, atts);
        doc->in_link = 1;
    } else if (doc->depth == 2 && strcmp(el, "joint") == 0) {
        start_joint(doc, atts);
    } else if (doc->depth == 3 && doc->in_joint >= 0) {
        joint_child_element(doc, el, atts);
    } else if (doc->want_colls && doc->in_link && doc->depth >= 3 && doc->depth <= 5) {
        collision_element(doc, el, atts);
    }
}

static void XMLCALL on_end(void *ud, const XML_Char *el)
{
    u_doc *doc = (u_doc *)ud;
    (void)el;
    if (doc->depth == 2) {
        doc->in_joint = -1;
        doc->in_link = 0;
    }
    if (doc->depth == 3)
        doc->in_coll = -1;
    doc->depth--;
}

int cli_xml_feed(XML_Parser parser, FILE *fp, FILE *msg, const char *name)
{
    char buf[8192];
    int final = 0;
    while (final == 0) {
        size_t n;
        errno = 0;
        n = fread(buf, 1, sizeof buf, fp);
        if (ferror(fp)) {
            if (errno != EINTR) {
                cli_report(msg, name, 0, "read error%s%s", errno != 0 ? ": " : "",
                           errno != 0 ? strerror(errno) : "");
                return -1;
            }
            clearerr(fp);
        }
        cli_signal_check();
        final = feof(fp) ? 1 : 0;
        if (XML_Parse(parser, buf, (int)n, final) == XML_STATUS_ERROR)
            return 1;
    }
    return 0;
}

/* Parse the whole stream after its first len bytes, prefix; 0, or -1 after a message. */
static int parse_stream(u_doc *doc, FILE *fp, const char *prefix, size_t len)
{
    int refused = len > 0 && XML_Parse(doc->parser, prefix, (int)len, 0) == XML_STATUS_ERROR;
    if (!refused) {
        int fed = cli_xml_feed(doc->parser, fp, doc->msg, doc->name);
        if (fed < 0)
            return -1;
        refused = fed == 1;
    }
    if (doc->bad)
        return -1;
    if (refused && XML_GetErrorCode(doc->parser) == XML_ERROR_NO_MEMORY) {
        /* expat's allocations failed: the file may well be fine, this machine is short. */
        doc->oom = 1;
        cli_report(doc->msg, doc->name, cur_line(doc), "out of memory while reading the XML");
        return -1;
    }
    if (refused) {
        cli_report(doc->msg, doc->name, cur_line(doc), "not well-formed XML: %s",
                   XML_ErrorString(XML_GetErrorCode(doc->parser)));
        return -1;
    }
    if (!doc->robot_seen) {
        cli_report(doc->msg, doc->name, 0, "no <robot> element");
        return -1;
    }
    return 0;
}

/* --- the tree ------------------------------------------------------------ */

/* A link's name and index, sorted by name to find links fast. */
typedef struct u_name {
    const char *name;
    int index;
} u_name;

static int by_name(const void *a, const void *b)
{
    return strcmp(((const u_name *)a)->name, ((const u_name *)b)->name);
}

/* Index of the link called name via the sorted index, or -1. */
static int find_link(const u_doc *doc, const u_name sorted[], const char *name)
{
    int lo = 0, hi = doc->nlinks - 1;
    while (lo <= hi) {
        int mid = lo + (hi - lo) / 2, c = strcmp(sorted[mid].name, name);
        if (c == 0)
            return sorted[mid].index;
        if (c < 0)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

static int resolve_joint(u_doc *doc, const u_name sorted[], u_joint *j)
{
    if (!j->has_parent || !j->has_child) {
        cli_report(doc->msg, doc->name, j->line, "joint '%s' needs a <parent> and a <child>", j->name);
        return -1;
    }
    j->parent_link = find_link(doc, sorted, j->parent);
    j->child_link = find_link(doc, sorted, j->child);
    if (j->parent_link < 0 || j->child_link < 0) {
        cli_report(doc->msg, doc->name, j->line, "joint '%s' names link '%s', which is not in the file",
                   j->name, j->parent_link < 0 ? j->parent : j->child);
        return -1;
    }
    if (doc->links[j->child_link].parent >= 0) {
        cli_report(doc->msg, doc->name, j->line, "link '%s' has a second parent (joints '%s' and '%s')",
                   j->child, doc->joints[doc->links[j->child_link].parent].name, j->name);
        return -1;
    }
    doc->links[j->child_link].parent = (int)(j - doc->joints);
    doc->links[j->parent_link].nchildren++;
    return 0;
}

/* Links and joints tied together: names unique, one parent each, no loop. */
static int build_tree(u_doc *doc)
{
    u_name *sorted;
    int i, rc = 0;
    unsigned char *state;
    sorted = malloc(((size_t)doc->nlinks + 1) * sizeof *sorted);
    state = calloc((size_t)doc->nlinks + 1, 1);
    if (sorted == NULL || state == NULL) {
        free(sorted);
        free(state);
        cli_report(doc->msg, doc->name, 0, "out of memory");
        doc->oom = 1;
        return -1;
    }
    for (i = 0; i < doc->nlinks; i++) {
        sorted[i].name = doc->links[i].name;
        sorted[i].index = i;
    }
    qsort(sorted, (size_t)doc->nlinks, sizeof *sorted, by_name);
    for (i = 1; i < doc->nlinks && rc == 0; i++)
        if (strcmp(sorted[i].name, sorted[i - 1].name) == 0) {
            const u_link *l = &doc->links[sorted[i].index > sorted[i - 1].index ? sorted[i].index
                                                                                 : sorted[i - 1].index];
            cli_report(doc->msg, doc->name, l->line, "a second link named '%s'", l->name);
            rc = -1;
        }
    for (i = 0; i < doc->njoints && rc == 0; i++)
        rc = resolve_joint(doc, sorted, &doc->joints[i]);
    /* A loop: walking up from a link comes back to a link of the same walk
     * (state 1) before a root or an already checked link (state 2). */
    for (i = 0; i < doc->nlinks && rc == 0; i++) {
        int l = i, steps;
        for (steps = 0; steps <= doc->nlinks && state[l] == 0; steps++) {
            state[l] = 1;
            if (doc->links[l].parent < 0)
                break;
            l = doc->joints[doc->links[l].parent].parent_link;
        }
        if (state[l] == 1 && doc->links[l].parent >= 0 && steps > 0) {
            const u_joint *j = &doc->joints[doc->links[l].parent];
            cli_report(doc->msg, doc->name, j->line, "the joints form a loop through link '%s'",
                       doc->links[l].name);
            rc = -1;
        }
        for (l = i, steps = 0; steps <= doc->nlinks && state[l] == 1; steps++) {
            state[l] = 2;
            if (doc->links[l].parent < 0)
                break;
            l = doc->joints[doc->links[l].parent].parent_link;
        }
    }
    free(sorted);
    free(state);
    return rc;
}

static int link_named(const u_doc *doc, const char *name)
{
    int i;
    for (i = 0; i < doc->nlinks; i++)
        if (strcmp(doc->links[i].name, name) == 0)
            return i;
    return -1;
}

/* 1 when link l lies below (or is) link base (one walk up: for a single link). */
static int below(const u_doc *doc, int l, int base)
{
    int steps;
    for (steps = 0; steps <= doc->nlinks; steps++) {
        if (l == base)
            return 1;
        if (doc->links[l].parent < 0)
            return 0;
        l = doc->joints[doc->links[l].parent].parent_link;
    }
    return 0;
}

/* The base link: --base, or the only root. */
static int choose_base(const u_doc *doc, const char *base)
{
    int i, root = -1, nroots = 0;
    if (base != NULL) {
        int l = link_named(doc, base);
        if (l < 0)
            cli_report(doc->msg, doc->name, doc->robot_line, "--base: no link named '%s'", base);
        return l;
    }
    for (i = 0; i < doc->nlinks; i++)
        if (doc->links[i].parent < 0) {
            nroots++;
            if (root < 0)
                root = i;
        }
    if (nroots == 1)
        return root;
    if (nroots == 0)
        cli_report(doc->msg, doc->name, doc->robot_line, "no links");
    else
        cli_report(doc->msg, doc->name, doc->robot_line,
                   "%d links have no parent ('%s' and more): give --base", nroots, doc->links[root].name);
    return -1;
}

/*
 * Whether each link lies below (or is) base, into mark[] (1 below, 2 not),
 * each link's walk up stopping at the first link already marked: linear in
 * the links, however deep and bushy the tree.  0, or -1 out of memory.
 */
static int mark_below(const u_doc *doc, int base, unsigned char mark[])
{
    int i;
    memset(mark, 0, (size_t)doc->nlinks);
    mark[base] = 1;
    for (i = 0; i < doc->nlinks; i++) {
        int l = i, steps, m;
        for (steps = 0; steps <= doc->nlinks && mark[l] == 0; steps++) {
            if (doc->links[l].parent < 0)
                break;
            l = doc->joints[doc->links[l].parent].parent_link;
        }
        m = mark[l] == 1 ? 1 : 2;
        for (l = i, steps = 0; steps <= doc->nlinks && mark[l] == 0; steps++) {
            mark[l] = (unsigned char)m;
            if (doc->links[l].parent < 0)
                break;
            l = doc->joints[doc->links[l].parent].parent_link;
        }
        if ((i & 4095) == 0)
            cli_signal_check();
    }
    return 0;
}

/* The leaves below base, listed (the first few) for the message: their number, the last in *leaf. */
static int list_leaves(const u_doc *doc, int base, const unsigned char mark[], char list[], size_t cap,
                       int *leaf)
{
    size_t pos = 0;
    int i, nleaves = 0, cut = 0;
    list[0] = '\0';
    for (i = 0; i < doc->nlinks; i++) {
        if (doc->links[i].nchildren != 0 || i == base || mark[i] != 1)
            continue;
        nleaves++;
        *leaf = i;
        if (pos < cap - 80) {
            int w = snprintf(list + pos, cap - pos, "%s'%.60s'", pos ? ", " : "", doc->links[i].name);
            pos += w > 0 ? (size_t)w : 0;
        } else if (!cut) {
            cut = 1;
            (void)snprintf(list + pos, cap - pos, ", ...");
        }
    }
    return nleaves;
}

/* The tip link: --tip (below the base), or the only leaf below the base. */
static int choose_tip(u_doc *doc, int base, const char *tip)
{
    char list[512];
    unsigned char *mark;
    int leaf = -1, nleaves;
    if (tip != NULL) {
        int l = link_named(doc, tip);
        if (l < 0) {
            cli_report(doc->msg, doc->name, doc->robot_line, "--tip: no link named '%s'", tip);
            return -1;
        }
        if (!below(doc, l, base)) {
            cli_report(doc->msg, doc->name, doc->links[l].line, "tip link '%s' is not below base link '%s'",
                       tip, doc->links[base].name);
            return -1;
        }
        return l;
    }
    mark = malloc((size_t)doc->nlinks + 1);
    if (mark == NULL) {
        doc->oom = 1;
        cli_report(doc->msg, doc->name, 0, "out of memory");
        return -1;
    }
    (void)mark_below(doc, base, mark);
    nleaves = list_leaves(doc, base, mark, list, sizeof list, &leaf);
    free(mark);
    if (nleaves == 1)
        return leaf;
    if (nleaves == 0)
        cli_report(doc->msg, doc->name, doc->links[base].line, "no link below base link '%s'",
                   doc->links[base].name);
    else
        cli_report(doc->msg, doc->name, doc->robot_line, "%d leaf links below '%s': give --tip (%s)",
                   nleaves, doc->links[base].name, list);
    return -1;
}

/* --- the model ------------------------------------------------------------ */

static void transform_identity(swarmik_real T[12])
{
    int r;
    for (r = 0; r < 12; r++)
        T[r] = (r % 5 == 0) ? SWARMIK_R(1) : SWARMIK_R(0);
}

/*
 * A rotation R whose z column is the unit vector u (Duff et al. 2017,
 * "Building an orthonormal basis, revisited"): exact, with 0/+-1 entries,
 * for the coordinate axes; R = I for +z.
 */
static void axis_frame(const double u[3], swarmik_real R[12])
{
    double sign = u[2] < 0 ? -1.0 : 1.0, a = -1.0 / (sign + u[2]), b = u[0] * u[1] * a;
    double x[3], y[3];
    int r;
    x[0] = 1.0 + sign * u[0] * u[0] * a;
    x[1] = sign * b;
    x[2] = -sign * u[0];
    y[0] = b;
    y[1] = sign + u[1] * u[1] * a;
    y[2] = -u[1];
    for (r = 0; r < 3; r++) {
        R[4 * r] = (swarmik_real)x[r];
        R[4 * r + 1] = (swarmik_real)y[r];
        R[4 * r + 2] = (swarmik_real)u[r];
        R[4 * r + 3] = 0;
    }
}

static void transform_transpose_rot(swarmik_real D[12], const swarmik_real R[12])
{
    int r, c;
    for (r = 0; r < 3; r++) {
        for (c = 0; c < 3; c++)
            D[4 * r + c] = R[4 * c + r];
        D[4 * r + 3] = 0;
    }
}

/*
 * The joint's axis as a unit vector: any finite nonzero direction is kept
 * (a tiny one, whose squares underflow, is scaled by its largest entry
 * first).  0, or -1 after a message when it is 0.
 */
static int unit_axis(const u_doc *doc, const u_joint *j, double u[3])
{
    double len = sqrt(j->axis[0] * j->axis[0] + j->axis[1] * j->axis[1] + j->axis[2] * j->axis[2]);
    double a[3], m = 0;
    int k;
    for (k = 0; k < 3; k++) {
        a[k] = j->axis[k];
        m = fabs(a[k]) > m ? fabs(a[k]) : m;
    }
    if (!(m > 0)) {
        cli_report(doc->msg, doc->name, j->axis_line > 0 ? j->axis_line : j->line,
                   "joint '%s': the axis has length 0", j->name);
        return -1;
    }
    if (!(len >= 1e-100)) {
        for (k = 0; k < 3; k++)
            a[k] /= m;
        len = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    }
    for (k = 0; k < 3; k++)
        u[k] = a[k] / len;
    return 0;
}

/* A moving joint of the chain, checked: 0, or -1 after a message. */
static int check_moving(const u_doc *doc, const u_joint *j, double u[3])
{
    if (j->mimic) {
        cli_report(doc->msg, doc->name, j->line, "joint '%s' mimics another joint: not supported in a chain",
                   j->name);
        return -1;
    }
    if (j->type == J_FLOATING || j->type == J_PLANAR) {
        cli_report(doc->msg, doc->name, j->line,
                   "joint '%s' is %s: a chain takes revolute, continuous, prismatic and fixed joints",
                   j->name, type_name[j->type]);
        return -1;
    }
    if ((j->type == J_REVOLUTE || j->type == J_PRISMATIC) && !j->has_limit) {
        cli_report(doc->msg, doc->name, j->line, "%s joint '%s' has no <limit lower upper>",
                   type_name[j->type], j->name);
        return -1;
    }
    if (j->type != J_CONTINUOUS && j->lower > j->upper) {
        cli_report(doc->msg, doc->name, j->limit_line, "joint '%s': limit lower %.17g is above upper %.17g",
                   j->name, j->lower, j->upper);
        return -1;
    }
    return unit_axis(doc, j, u);
}

/* The chain's joints from base to tip into path[]; their number, or -1 after a message. */
static int chain_path(const u_doc *doc, int base, int tip, int path[])
{
    int l = tip, n = 0, k, moving = 0;
    while (l != base && n < doc->njoints) {
        int j = doc->links[l].parent;
        path[n++] = j;
        l = doc->joints[j].parent_link;
    }
    for (k = 0; k < n / 2; k++) {
        int t = path[k];
        path[k] = path[n - 1 - k];
        path[n - 1 - k] = t;
    }
    for (k = 0; k < n; k++) {
        const u_joint *j = &doc->joints[path[k]];
        if (j->type != J_FIXED)
            moving++;
        if (moving > SWARMIK_MAX_JOINTS && j->type != J_FIXED) {
            cli_report(doc->msg, doc->name, j->line,
                       "joint '%s' is moving joint %d: more than SWARMIK_MAX_JOINTS (%d) of this build",
                       j->name, moving, SWARMIK_MAX_JOINTS);
            return -1;
        }
    }
    if (moving == 0) {
        cli_report(doc->msg, doc->name, doc->links[tip].line,
                   "no moving joint between base link '%s' and tip link '%s'", doc->links[base].name,
                   doc->links[tip].name);
        return -1;
    }
    return n;
}

/* The exact conversion of urdf.h into def. */
/* (lf, lT: NULL, or each chain link's frame and pose in it before fix_link_poses.) */
static int convert(const u_doc *doc, const int path[], int n, swarmik_robot_def *def,
                   swarmik_real vmax[], int lf[], swarmik_real lT[][12])
{
    swarmik_real acc[12], O[12], R[12], xyz[3], rpy[3];
    int k, m = 0, c;
    transform_identity(acc);
    memset(def, 0, sizeof *def);
    if (lf != NULL) {
        int b = doc->joints[path[0]].parent_link;
        lf[b] = 0;
        transform_identity(lT[b]);
    }
    for (k = 0; k < n; k++) {
        const u_joint *j = &doc->joints[path[k]];
        swarmik_joint_def *jd;
        double u[3];
        for (c = 0; c < 3; c++) {
            xyz[c] = (swarmik_real)j->xyz[c];
            rpy[c] = (swarmik_real)j->rpy[c];
        }
        swarmik_transform_rpy(O, xyz, rpy);
        swarmik_transform_mul(acc, acc, O);
        if (j->type == J_FIXED) { /* a leftover <mimic> cannot move it */
            if (lf != NULL) {
                lf[j->child_link] = m;
                memcpy(lT[j->child_link], acc, sizeof acc);
            }
            continue;
        }
        if (check_moving(doc, j, u) != 0)
            return -1;
        axis_frame(u, R);
        swarmik_transform_mul(acc, acc, R);
        jd = &def->joint[m];
        if (m == 0) {
            def->has_base = 1;
            memcpy(def->base, acc, sizeof acc);
        } else {
            jd->kind |= SWARMIK_JOINT_PRE;
            memcpy(jd->pre, acc, sizeof acc);
        }
        if (j->type == J_PRISMATIC)
            jd->kind |= SWARMIK_JOINT_PRISMATIC;
        if (j->type == J_CONTINUOUS)
            jd->kind |= SWARMIK_JOINT_UNLIMITED;
        jd->dh.qmin = (swarmik_real)j->lower;
        jd->dh.qmax = (swarmik_real)j->upper;
        vmax[m] = j->velocity > 0 ? (swarmik_real)j->velocity : 0;
        transform_transpose_rot(acc, R);
        m++;
        if (lf != NULL) {
            lf[j->child_link] = m;
            memcpy(lT[j->child_link], acc, sizeof acc);
        }
    }
    def->n = m;
    def->has_tool = 1;
    memcpy(def->tool, acc, sizeof acc);
    return 0;
}

/* Inverse of a rigid transform. */
static void rigid_inverse(swarmik_real D[12], const swarmik_real T[12])
{
    int r;
    transform_transpose_rot(D, T);
    for (r = 0; r < 3; r++)
        D[4 * r + 3] = -(D[4 * r] * T[3] + D[4 * r + 1] * T[7] + D[4 * r + 2] * T[11]);
}

/*
 * The chain links' poses from convert made poses in the library's frames
 * (robotparts.h): frame 0 is B, frame n ends with the tool transform.  Then
 * every other link behind fixed joints only takes its chain link's frame.
 */
static void fix_link_poses(const u_doc *doc, const swarmik_robot_def *def, int lf[],
                           swarmik_real lT[][12])
{
    swarmik_real Binv[12], Einv[12], O[12], xyz[3], rpy[3];
    int i, c;
    rigid_inverse(Binv, def->base);
    rigid_inverse(Einv, def->tool);
    for (i = 0; i < doc->nlinks; i++)
        if (lf[i] == 0)
            swarmik_transform_mul(lT[i], Binv, lT[i]);
        else if (lf[i] == def->n)
            swarmik_transform_mul(lT[i], Einv, lT[i]);
    for (i = 0; i < doc->nlinks; i++) {
        int l = i, steps, top;
        if (lf[i] >= 0)
            continue;
        for (steps = 0; steps < doc->nlinks && lf[l] < 0; steps++) {
            int jp = doc->links[l].parent;
            if (jp < 0 || doc->joints[jp].type != J_FIXED)
                break;
            l = doc->joints[jp].parent_link;
        }
        if (lf[l] < 0 || l == i)
            continue;
        /* down again from the chain link top, joint by joint (each walk is short) */
        top = l;
        while (top != i) {
            int down = i, jb = -1;
            while (down != top) {
                jb = doc->links[down].parent;
                if (doc->joints[jb].parent_link == top)
                    break;
                down = doc->joints[jb].parent_link;
            }
            for (c = 0; c < 3; c++) {
                xyz[c] = (swarmik_real)doc->joints[jb].xyz[c];
                rpy[c] = (swarmik_real)doc->joints[jb].rpy[c];
            }
            swarmik_transform_rpy(O, xyz, rpy);
            swarmik_transform_mul(lT[down], lT[top], O);
            lf[down] = lf[top];
            top = down;
        }
    }
}

/* The links and their collision spheres into parts; 0, or -1 out of memory. */
static int collect_parts(u_doc *doc, const int lf[], swarmik_real lT[][12], cli_robot_parts *p)
{
    cli_part_sphere cover[CLI_COVER_MAX];
    swarmik_real O[12], S[12], xyz[3], rpy[3];
    int i, k, c;
    p->link = calloc((size_t)doc->nlinks + 1, sizeof *p->link);
    p->shape = calloc((size_t)doc->ncolls + 1, sizeof *p->shape);
    if (p->link == NULL || p->shape == NULL)
        return -1;
    for (i = 0; i < doc->nlinks; i++) {
        cli_link *l = &p->link[i];
        l->name = dup_str(doc->links[i].name);
        if (l->name == NULL)
            return -1;
        p->nlinks++;
        l->frame = lf[i];
        l->line = doc->links[i].line;
        memcpy(l->T, lT[i], sizeof l->T);
    }
    for (i = 0; i < doc->ncolls; i++) {
        const u_coll *uc = &doc->colls[i];
        cli_shape *sh = &p->shape[p->nshapes];
        void *grown;
        int n;
        if (uc->kind < 0 || lf[uc->link] < 0)
            continue;
        for (c = 0; c < 3; c++) {
            xyz[c] = (swarmik_real)uc->xyz[c];
            rpy[c] = (swarmik_real)uc->rpy[c];
        }
        swarmik_transform_rpy(O, xyz, rpy);
        swarmik_transform_mul(S, lT[uc->link], O);
        sh->link = uc->link;
        sh->line = uc->line;
        sh->kind = (cli_shape_kind)uc->kind;
        memcpy(sh->dims, uc->dims, sizeof sh->dims);
        n = cli_cover_shape(sh->kind, sh->dims, S, cover, &sh->overshoot);
        sh->first = p->nspheres;
        sh->count = n;
        p->nshapes++;
        if (n == 0)
            continue;
        grown = realloc(p->sphere, ((size_t)p->nspheres + (size_t)n) * sizeof *p->sphere);
        if (grown == NULL)
            return -1;
        p->sphere = grown;
        for (k = 0; k < n; k++) {
            cover[k].frame = lf[uc->link];
            p->sphere[p->nspheres++] = cover[k];
        }
    }
    return 0;
}

static void free_doc(u_doc *doc)
{
    int i;
    for (i = 0; i < doc->nlinks; i++)
        free(doc->links[i].name);
    for (i = 0; i < doc->njoints; i++) {
        free(doc->joints[i].name);
        free(doc->joints[i].parent);
        free(doc->joints[i].child);
    }
    free(doc->links);
    free(doc->joints);
    free(doc->colls);
    if (doc->parser != NULL)
        XML_ParserFree(doc->parser);
}

/* Each link's frame and pose (robotparts.h) into parts: 0, or -1 after a message. */
static int read_parts(u_doc *doc, const int path[], int n, cli_robot_parts *parts)
{
    swarmik_robot_def *def = malloc(sizeof *def);
    swarmik_real vmax[SWARMIK_MAX_JOINTS], (*lT)[12] = malloc(((size_t)doc->nlinks + 1) * sizeof *lT);
    int *lf = malloc(((size_t)doc->nlinks + 1) * sizeof *lf), i, rc = -1;
    if (def != NULL && lT != NULL && lf != NULL) {
        for (i = 0; i < doc->nlinks; i++)
            lf[i] = -1;
        (void)convert(doc, path, n, def, vmax, lf, lT); /* it passed once already */
        fix_link_poses(doc, def, lf, lT);
        rc = collect_parts(doc, lf, lT, parts);
    }
    if (rc != 0) {
        doc->oom = 1;
        cli_report(doc->msg, doc->name, 0, "out of memory");
    }
    free(def);
    free(lT);
    free(lf);
    return rc;
}

static int read_chain(u_doc *doc, const char *base, const char *tip, swarmik_robot *robot,
                      swarmik_real vmax_out[], cli_robot_parts *parts)
{
    swarmik_real vmax[SWARMIK_MAX_JOINTS] = {0};
    swarmik_robot_def *def;
    int *path, b, t, n, rc = -1;
    swarmik_status st;
    if (build_tree(doc) != 0)
        return -1;
    b = choose_base(doc, base);
    t = b < 0 ? -1 : choose_tip(doc, b, tip);
    if (t < 0)
        return -1;
    path = malloc(((size_t)doc->njoints + 1) * sizeof *path);
    def = malloc(sizeof *def);
    if (path == NULL || def == NULL) {
        free(path);
        free(def);
        doc->oom = 1;
        cli_report(doc->msg, doc->name, 0, "out of memory");
        return -1;
    }
    n = chain_path(doc, b, t, path);
    if (n > 0 && convert(doc, path, n, def, vmax, NULL, NULL) == 0) {
        st = swarmik_robot_build(robot, def);
        if (st == SWARMIK_OK && vmax_out != NULL)
            memcpy(vmax_out, vmax, sizeof vmax);
        if (st == SWARMIK_OK)
            rc = parts != NULL ? read_parts(doc, path, n, parts) : 0;
        else
            cli_report(doc->msg, doc->name, doc->robot_line, "robot rejected: %s", swarmik_status_name(st));
    }
    free(path);
    free(def);
    return rc;
}

int cli_urdf_read(FILE *fp, const char *name, FILE *msg, const char *prefix, size_t len,
                  long line0, const char *base, const char *tip, swarmik_robot *robot,
                  swarmik_real vmax[], cli_robot_parts *parts)
{
    u_doc doc;
    int rc;
    memset(&doc, 0, sizeof doc);
    doc.name = name;
    doc.msg = msg;
    doc.in_joint = -1;
    doc.in_coll = -1;
    doc.want_colls = parts != NULL;
    doc.line0 = line0;
    robot->n = 0;
    doc.parser = XML_ParserCreate(NULL);
    if (doc.parser == NULL) {
        cli_report(msg, name, 0, "out of memory");
        return CLI_EXIT_OSERR;
    }
    XML_SetUserData(doc.parser, &doc);
    XML_SetElementHandler(doc.parser, on_start, on_end);
    rc = parse_stream(&doc, fp, prefix, len);
    if (rc == 0)
        rc = read_chain(&doc, base, tip, robot, vmax, parts);
    if (rc != 0)
        robot->n = 0;
    rc = rc == 0 ? 0 : (doc.oom ? CLI_EXIT_OSERR : CLI_EXIT_DATAERR);
    free_doc(&doc);
    return rc;
}

#else /* URDF=0: built without expat */

int cli_urdf_read(FILE *fp, const char *name, FILE *msg, const char *prefix, size_t len,
                  long line0, const char *base, const char *tip, swarmik_robot *robot,
                  swarmik_real vmax[], cli_robot_parts *parts)
{
    (void)parts;
    (void)fp;
    (void)line0;
    (void)vmax;
    (void)prefix;
    (void)len;
    (void)base;
    (void)tip;
    robot->n = 0;
    cli_report(msg, name, 0, "this is a URDF, and this swarmik was built without URDF support (make URDF=0)");
    return CLI_EXIT_DATAERR;
}

#endif
