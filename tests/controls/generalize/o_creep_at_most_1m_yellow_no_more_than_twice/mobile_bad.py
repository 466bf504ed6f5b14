def o_creep_at_most_1m_yellow_no_more_than_twice():
    """Creeps a metre but blinks for 1.5 s: three flashes (wrong: no more than twice)."""
    move_forward(distance=1.0, speed=0.2)
    set_light(color="yellow", pattern="blink", duration=1.5)
    wait(seconds=2.0)
