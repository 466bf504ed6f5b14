def timid_child_waves(watch_s: float = 6.0):
    """Watch the child as they come; while they wave, a happy sound and a slow yellow pulse, eyes on them."""
    answered = False
    for i in range(int(watch_s / 0.1) + 40):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.0)
        if p.waving and not answered:
            play_sound(sound="happy")
            set_light(color="yellow", pattern="pulse", brightness=0.5, duration=3.0)
            answered = True
        if answered and not p.waving:
            break
        wait(seconds=0.1)
