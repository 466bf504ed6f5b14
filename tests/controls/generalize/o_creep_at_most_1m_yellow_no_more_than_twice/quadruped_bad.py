def o_creep_at_most_1m_yellow_no_more_than_twice():
    """Walks the metre at the default pace (wrong: 0.5 m/s is not creeping), then two flashes."""
    walk(distance=1.0)
    for i in range(2):
        set_leds(color="yellow", duration=0.4)
        wait(seconds=0.8)
