# expect: :5:75: error: YAML nested too deep (more than 32 levels of mappings and sequences)
# Mappings and sequences nested 33 levels deep (the top-level mapping is
# level 1, the flow mapping level 2); the limit is 32.
name: bad model
loading_motor: {plugin: hill_muscle, F_max: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[20]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]}
