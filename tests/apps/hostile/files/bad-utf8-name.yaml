name: "bad ÿþ name"
sim:
  max_time: 0.05 s
