# common.gp -- loaded by static.gp, approach.gp, sliding.gp, snapshots.gp
# and sweep.gp.  Set on the command line (tools/plot/recip-plot): dir (the
# run folder), out (the picture), term (the terminal: pngcairo, pdfcairo
# or svg), A (this folder, with a trailing /).
if (!exists("A")) A = "tools/plot/"
if (!exists("term")) term = "pngcairo size 1000,720 enhanced font ',11'"
if (!exists("dir")) print "set dir='OUTPUT FOLDER'"; exit status 2
set terminal @term
set output out
# a summary.dat key ("nan" when missing), the deck's TITLE, a field of a
# card of deck.echo by its name (also in a deck in physical units, whose
# groups the echo writes as comments: deckval.awk)
sval(k) = system(sprintf("awk -v k='%s' '$1 == k { v = $2 } END { print (v == \"\" ? \"nan\" : v) }' '%s/summary.dat' 2>/dev/null", k, dir))
field(card, name) = real(system(sprintf("awk -v card='%s' -v name='%s' -f '%sdeckval.awk' '%s/deck.echo' 2>/dev/null | awk '{ print $1 + 0 } END { if (!NR) print 0 }'", card, name, A, dir)))
# a table's column by its name on the header line after the '# col K:'
# lines (0: none), and its axis label "meaning NAME (unit)" from them
colno(f, name) = int(system(sprintf("awk -v n='%s' '/^# col [0-9]+:/ { h = 1; next } h == 1 { k = split($0, w); for (i = 2; i <= k; i++) if (w[i] == n) c = i - 1; exit } END { print c + 0 }' '%s' 2>/dev/null", name, f)))
label(f, name) = system(sprintf("awk -v name='%s' -f '%slabel.awk' '%s' 2>/dev/null", name, A, f))
# (titles are drawn noenhanced: shown as typed, summary keys by their names)
title = system(sprintf("sed -n 's/^TITLE *//p' '%s/deck.echo' 2>/dev/null | head -n 1", dir))
if (title eq "") title = dir
# a two-line multiplot title: the deck's TITLE, then line2 (the summary
# keys), as two labels above the panels (in a multiplot title an underscore
# of the first line is drawn over the second line's text); `unset label 98;
# unset label 99` after the first panel
title2 = "set multiplot layout ROWS, COLS margins LM, RM, 0.09, 0.87 spacing 0.1, 0.06; " . \
    "set label 98 title at screen 0.5, screen 0.965 center font ',12' noenhanced front; " . \
    "set label 99 line2 at screen 0.5, screen 0.925 center font ',11' noenhanced front"
LM = 0.1; RM = 0.96
set grid lc rgb "#dddddd"
# keys never over the data: outside the panels (each script places them)
set key box opaque samplen 2
set mxtics
set mytics
