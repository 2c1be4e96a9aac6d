name: t
repeats: 2
frames: [0, 5]
only: [a, b]
x: &a [1, 2]
y: *a
path: ${HOME:-/tmp}
