# Any multivector of conformal geometric algebra, exactly: the coefficient values[k] belongs to the
# basis blade blades[k]. A blade is the bitmask of its null-basis vectors, e0 = 1, e1 = 2, e2 = 4,
# e3 = 8, ei = 16 (so e12 = 6, e123i = 30, the pseudoscalar e0123i = 31), each blade the outer product
# of its vectors in ascending order. Blades not listed are zero; each blade is listed at most once.
# What a typed message cannot hold (an imaginary point pair, a weight, a motor) travels as this.
uint8[] blades
float64[] values
