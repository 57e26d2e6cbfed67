name: empty
objects: []
