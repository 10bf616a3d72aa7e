# Check fault (skinsim check): an ADC with a 4.096 V reference while Senscon still converts
# codes with the 5 V ADC's LSB (5 / 256 V): adc.lsb-mismatch (every reading 1.22x too high).
name: "check-adc-reference"
world:
  obstacles:
    - name: "box"
      shape: "box"
      x_m: 0.6
      y_m: 0.25
      size_x_m: 0.2
      size_y_m: 0.1
host:
  targets:
    - theta1_deg: 40
      theta2_deg: 0
sim:
  max_time: 2 s
hardware:
  adc:
    vref_v: 4.096
