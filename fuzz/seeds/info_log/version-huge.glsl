/* c */ // x
  #  version 99999999999 es
