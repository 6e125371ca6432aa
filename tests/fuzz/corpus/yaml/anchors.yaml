defaults: &d {resolution_deg: 5.0}
resolution_deg: 2.0
list: [1, 2, *d]
nested: {a: {b: [x, y, {c: d}]}}
