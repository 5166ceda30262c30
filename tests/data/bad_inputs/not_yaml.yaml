platform: [1, 2
members: {
