# expect: :2:1: error: expected a mapping of sections at the top level (loading_motor, unlatching_motor, spring, latch, load), got a scalar
just a string
