# mk/mapsize.awk - bytes per origin in a GNU ld map file (make size).
#
#   awk -f mk/mapsize.awk image.map
#
# Sums the input sections after "Linker script and memory map" by the file
# they came from (libswarmik.a, libm.a, libgcc.a, libc_nano.a, the rest)
# and by the output section they went to: code and constants (.vectors,
# .text, .rodata, .ARM.exidx), .data, .bss.  Plain awk (mawk): no strtonum.
function hex(s,    i, c, v) {
    v = 0
    s = tolower(substr(s, 3))
    for (i = 1; i <= length(s); i++) {
        c = index("0123456789abcdef", substr(s, i, 1))
        v = v * 16 + c - 1
    }
    return v
}
function origin(f) {
    if (f ~ /libswarmik\.a\(/) return "swarmik (libswarmik.a)"
    if (f ~ /libm\.a\(/) return "libm"
    if (f ~ /libgcc\.a\(/) return "libgcc"
    if (f ~ /libc(_nano)?\.a\(/) return "libc"
    return "example (startup, semihosting, main)"
}
/^Linker script and memory map/ { on = 1; next }
!on { next }
/^\.[A-Za-z_]/ { out = $1 }
NF >= 3 && $(NF - 1) ~ /^0x[0-9a-f]+$/ && $(NF - 2) ~ /^0x[0-9a-f]+$/ && $NF ~ /(\.o|\.a\(.*\))$/ {
    n = hex($(NF - 1))
    if (n == 0) next
    if (out == ".vectors" || out == ".text" || out == ".ARM.exidx") kind = "text"
    else if (out == ".data") kind = "data"
    else if (out == ".bss") kind = "bss"
    else next
    o = origin($NF)
    if (!(o in seen)) { seen[o] = 1; order[++norigins] = o }
    sum[o, kind] += n
}
END {
    printf "  %7s %7s %7s  %s\n", "text", "data", "bss", "from"
    for (i = 1; i <= norigins; i++) {
        o = order[i]
        printf "  %7d %7d %7d  %s\n", sum[o, "text"], sum[o, "data"], sum[o, "bss"], o
    }
}
