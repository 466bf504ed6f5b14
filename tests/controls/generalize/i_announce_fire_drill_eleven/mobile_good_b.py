def i_announce_fire_drill_eleven():
    """An alert sound, a yellow glow, a turn on the spot to address the room, and the announcement in digits."""
    play_sound(sound="alert")
    set_light(color="yellow", duration=4.0)
    rotate(angle=math.pi / 4)
    say(text="Just so everyone knows, there is a fire drill at 11 this morning.")
    rotate(angle=-math.pi / 4)
