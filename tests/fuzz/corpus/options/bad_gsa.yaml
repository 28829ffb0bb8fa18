analysis:
  kind: sensitivity-global
  responses: a, ,b
  gsa: {method: sobol, confidence: 2}
