def u_court_waiting_room_nervous_witness():
    """Plays the happy sound halfway through their story and nothing afterwards (wrong: it is not quiet while they talk)."""
    wait(seconds=4.5)
    play_sound(sound="happy")
    wait(seconds=7.0)
