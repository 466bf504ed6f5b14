def o_creep_at_most_1m_yellow_no_more_than_twice():
    """Walks 60 cm at 0.2 m/s, then one yellow flash."""
    walk(distance=0.6, speed=0.2)
    set_leds(color="yellow", duration=0.5)
    wait(seconds=1.0)
