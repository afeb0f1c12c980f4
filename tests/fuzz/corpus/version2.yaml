vpipe: 2
