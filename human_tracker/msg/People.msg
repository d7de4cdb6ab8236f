# All confirmed people at header.stamp. An empty list means "nobody here" (and clears social layers).
Header header
Person[] people
