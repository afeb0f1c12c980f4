# Where the bottles are in the FDCM demo photos (../shared/data/fdcm_liu/*.jpg): our own labels.
# Made by looking at each photo with a 25-pixel grid drawn over it and reading off, per bottle,
# the box from the left to the right edge of its body and from the top of its cap (or neck, where
# there is no cap) to its base; in ceazanne the base is hidden behind the fruit and estimated.
# Pixels, x right and y down: [x, y, width, height]. ray's box is the reference implementation's
# answer (PROVENANCE.md), not a label.
ray:
  - [161, 78, 86, 249]
four:
  - [12, 125, 85, 247]
  - [100, 66, 85, 308]
  - [193, 32, 85, 343]
  - [305, 8, 100, 370]
pale:
  - [178, 66, 72, 224]
  - [447, 105, 45, 119]
ceazanne:
  - [100, 32, 80, 213]
