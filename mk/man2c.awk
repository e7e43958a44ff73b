# mk/man2c.awk - swarmik.1 as plain text in a C array, for `swarmik man`
# (the full reference where no man is installed).
#
#   awk -f mk/man2c.awk swarmik.1 > man_text.c
#
# The troff subset the page uses: .SH and .SS headings (column 0 and 3),
# .PP paragraphs, .TP tags (tag at the indent, body 7 further), .RS/.RE,
# .nf/.fi, .br, the font macros (.B .I .BR .RB .BI .IB .IR .RI) and the
# escapes \f[BIRP] \- \e \(:o \& \".  Filled text is wrapped at 78 columns,
# body text indented 7 as man does.  Each output line is one C string (below
# the 4095 characters C99 promises), the array ends with NULL.

function flush(    line, w, n, i, words, pad) {
    if (para == "")
        return
    n = split(para, words, " ")
    pad = sprintf("%*s", indent, "")
    line = ""
    for (i = 1; i <= n; i++) {
        if (line != "" && length(pad line " " words[i]) > 78) {
            emit(pad line)
            line = ""
        }
        line = line == "" ? words[i] : line " " words[i]
    }
    if (line != "")
        emit(pad line)
    para = ""
    if (tag_pending) {
        tag_pending = 0
        indent = base + 7
    }
}

# One line as a C string literal: backslash and quote escaped, one by one
# (awk's gsub replacements treat backslashes differently from one awk to another).
function emit(s,    out, i, c) {
    out = ""
    for (i = 1; i <= length(s); i++) {
        c = substr(s, i, 1)
        out = out ((c == "\\" || c == "\"") ? "\\" c : c)
    }
    printf "    \"%s\",\n", out
    blank = 0
}

function gap() {
    flush()
    if (!blank) {
        print "    \"\","
        blank = 1
    }
}

# The text of a line: escapes out.
function text(s) {
    sub(/\\".*/, "", s)
    gsub(/\\f[BIRP]/, "", s)
    gsub(/\\-/, "-", s)
    gsub(/\\\(:o/, "o", s)
    gsub(/\\&/, "", s)
    gsub(/\\e/, "\\", s)
    gsub(/\\ /, " ", s)
    return s
}

# A macro's arguments joined: quoted words kept whole, alternating fonts run together.
function args(s, joined,    out, w, q) {
    out = ""
    while (s != "") {
        sub(/^[ \t]+/, "", s)
        if (s == "")
            break
        if (substr(s, 1, 1) == "\"") {
            q = index(substr(s, 2), "\"")
            if (q == 0) { w = substr(s, 2); s = "" }
            else { w = substr(s, 2, q - 1); s = substr(s, q + 2) }
        } else {
            q = match(s, /[ \t]/)
            if (q == 0) { w = s; s = "" }
            else { w = substr(s, 1, q - 1); s = substr(s, q) }
        }
        out = out == "" ? w : out (joined ? "" : " ") w
    }
    return text(out)
}

function add(s) {
    if (nofill) {
        emit(sprintf("%*s", indent, "") s)
        return
    }
    para = para == "" ? s : para " " s
    if (tag_line) {
        tag_line = 0
        # the tag: a line of its own, the body below it
        flush()
        tag_pending = 0
        indent = base + 7
    }
}

BEGIN {
    print "/* Generated from swarmik.1 by mk/man2c.awk: do not edit. */"
    print "#include <stddef.h>"
    print "extern const char *const cli_man_lines[];"
    print "const char *const cli_man_lines[] = {"
    base = 7; indent = 7; blank = 1
}

/^\.\\"/ { next }
/^\.TH/ { next }
/^\.SH / { gap(); base = 7; indent = 0; nofill = 0; emit(args(substr($0, 5), 0)); indent = 7; next }
/^\.SS / { gap(); base = 7; indent = 7; emit("   " args(substr($0, 5), 0)); next }
/^\.PP/ { gap(); indent = base; next }
/^\.TP/ { gap(); indent = base; tag_line = 1; next }
/^\.RS/ { flush(); base += 4; indent = base; next }
/^\.RE/ { flush(); base -= 4; indent = base; next }
/^\.nf/ { flush(); nofill = 1; next }
/^\.fi/ { nofill = 0; next }
/^\.br/ { flush(); next }
/^\.(B|I) / { add(args(substr($0, 4), 0)); next }
/^\.(BR|RB|BI|IB|IR|RI) / { add(args(substr($0, 5), 1)); next }
/^\.$/ { next }
/^\./ { next }
{ add(text($0)) }

END {
    flush()
    print "    NULL"
    print "};"
}
