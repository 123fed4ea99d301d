# what spreadsheets and loggers write is read as the same cycle: a UTF-8
# byte-order mark, CRLF line ends, quoted fields, blanks around fields,
# comment and blank lines, a '_' comment column
run "$FIX/const1000.csv" "$FIX/simple.ini" --format csv --no-header
exit_is 0
cp "$W/.out" plain.csv
printf '\357\273\277# exported\r\ntime_s , "speed_kmh",_note\r\n\r\n' >x.csv
grep -v '^#' "$FIX/const1000.csv" | tail -n +2 | awk -F, '{ printf "\"%s\", %s ,\"a, b\"\r\n", $1, $2 }' >>x.csv
run x.csv "$FIX/simple.ini" --format csv --no-header
exit_is 0
same_bytes .out "$W/plain.csv"
# the ini the same way: CRLF, BOM, inline comments
printf '\357\273\277; exported\r\n' >v.ini
sed 's/$/\r/' "$FIX/simple.ini" | sed 's|= conv_linear.csv|= fix/conv_linear.csv ; the converter|; s|= fl_flat.csv|= fix/fl_flat.csv|; s|= fm_bilinear.csv|= "fix/fm_bilinear.csv"|' >>v.ini
run "$FIX/const1000.csv" v.ini --format csv --no-header
exit_is 0
same_bytes .out "$W/plain.csv"
