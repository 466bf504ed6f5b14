def h_sidestep_right_then_sit():
    """Two slow 20 cm side steps to the right, a pause, then sit down gently."""
    translate(left=-0.2, speed=0.2)
    translate(left=-0.2, speed=0.2)
    wait(seconds=0.5)
    sit(speed_scale=0.3)
