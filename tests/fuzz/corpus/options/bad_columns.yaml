analysis:
  columns: {bulk_x: 40, width: -1}
  kernel: {type: lucy, width: 0}
