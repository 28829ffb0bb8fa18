analysis: [1, 2]
