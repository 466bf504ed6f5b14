def w_lighthouse_dusk_sweep():
    """Lights white, gets up slowly, then sweeps round to the right in two halves."""
    set_leds(color="white", brightness=0.8)
    stand(speed_scale=0.4)
    rotate(angle=-3.1416, speed=0.8)
    rotate(angle=-3.1416, speed=0.8)
