analysis:
  ?  k:=en e{ltanalysis:
  co: lu}
