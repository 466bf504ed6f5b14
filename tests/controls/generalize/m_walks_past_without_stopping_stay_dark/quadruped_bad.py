def m_walks_past_without_stopping_stay_dark():
    """Greets them with a chime and a blue glow as they come near (wrong: they didn't stop, so quiet and dark)."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is not None:
        play_sound(sound="chime")
        set_leds(color="blue", duration=2.0)
        wait(seconds=2.0)
