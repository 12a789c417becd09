% A hand-written "encoding" with no step part: not causeway's interface.
#program base.
h(loc(a),table,0).
