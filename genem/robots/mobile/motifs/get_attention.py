def get_attention(color: str = "yellow"):
    """Get attention politely: a soft chime and two light blinks towards the person (no words).

    color: colour
    """
    person = nearest_person()
    if person is not None:
        look_at_person(person=person, speed=2.0)
    play_sound(sound="chime")
    for i in range(2):
        set_light(color=color, pattern="solid", brightness=1.0, duration=0.3)
        wait(seconds=0.6)
