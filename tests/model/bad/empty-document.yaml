# expect: :1:1: error: empty model file; expected a mapping of sections (loading_motor, unlatching_motor, spring, latch, load)
