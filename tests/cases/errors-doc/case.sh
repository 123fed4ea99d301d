# docs/errors.md lists exactly the catalogue (regenerate it with
# sh tests/errors_doc.sh > docs/errors.md)
sh "$ROOT/tests/errors_doc.sh" >doc.md
same_bytes doc.md "$ROOT/docs/errors.md"
