# common.gp -- loaded by static.gp, approach.gp, sliding.gp and sweep.gp.
# Set on the command line (tools/plot/recip-plot): dir (the run folder),
# out (the PNG), term (the terminal), A (this folder, with a trailing /).
if (!exists("A")) A = "tools/plot/"
if (!exists("term")) term = "pngcairo size 1000,720 enhanced font ',11'"
if (!exists("dir")) print "set dir='OUTPUT FOLDER'"; exit status 2
set terminal @term
set output out
# a summary.dat key ("nan" when missing), the deck's TITLE, a field of a
# card of deck.echo (fields are 10 columns wide from column 11)
sval(k) = system(sprintf("awk -v k='%s' '$1 == k { v = $2 } END { print (v == \"\" ? \"nan\" : v) }' '%s/summary.dat' 2>/dev/null", k, dir))
field(card, n) = system(sprintf("awk '$1 == \"%s\" { v = substr($0, %d, 10) } END { print v + 0 }' '%s/deck.echo' 2>/dev/null", card, 1 + 10 * n, dir))
# (titles are drawn noenhanced: shown as typed, summary keys by their names)
title = system(sprintf("sed -n 's/^TITLE *//p' '%s/deck.echo' 2>/dev/null | head -n 1", dir))
if (title eq "") title = dir
# a two-line multiplot title: the deck's TITLE, then line2 (the summary
# keys), as two labels above the panels (in a multiplot title an underscore
# of the first line is drawn over the second line's text); `unset label 98;
# unset label 99` after the first panel
title2 = "set multiplot layout ROWS, COLS margins 0.1, 0.96, 0.09, 0.87 spacing 0.1, 0.06; " . \
    "set label 98 title at screen 0.5, screen 0.965 center font ',12' noenhanced front; " . \
    "set label 99 line2 at screen 0.5, screen 0.925 center font ',11' noenhanced front"
set grid lc rgb "#dddddd"
set key box opaque samplen 2
set mxtics
set mytics
