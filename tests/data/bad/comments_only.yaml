# expect: an empty scenario
# a scenario whose keys were all commented out
# seed: 3

