def o_creep_at_most_1m_yellow_no_more_than_twice():
    """Creeps the full metre at 0.25 m/s, then blinks yellow for just under a second (two blinks)."""
    move_forward(distance=1.0, speed=0.25)
    set_light(color="yellow", pattern="blink", duration=0.9)
    wait(seconds=1.2)
