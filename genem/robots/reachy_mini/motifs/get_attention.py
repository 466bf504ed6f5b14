def get_attention():
    """Get attention politely: turn to the person with a soft chime and a lively antenna wiggle (no words)."""
    person = nearest_person()
    if person is not None:
        look_at_person(person=person, duration=0.6)
    play_sound(sound="chime")
    wiggle_antennas(times=3, amplitude=0.5, mirrored=False)
    wait(seconds=0.4)
