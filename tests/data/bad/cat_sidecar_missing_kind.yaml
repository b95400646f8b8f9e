family: x
manufacturer: ACME
