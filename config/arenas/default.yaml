# The default arena: deliberately far broader than one competition, so the models learn the
# patterns of commands rather than the words of one arena.
name: default
names: [adam, adel, aaliyah, abigail, adrian, aiden, alan, albert, alex, alexander, alexis, alfred,
  alice, alicia, allison, amanda, amber, amelia, amy, ana, andrea, andrew, angel, angela, anna,
  anne, anthony, aria, ariana, arthur, asher, ashley, aubrey, audrey, aurora, austin, ava, axel,
  barbara, beatrice, ben, benjamin, beth, betty, bianca, billy, blake, bob, bonnie, brandon,
  brenda, brian, brooke, bruce, bruno, caleb, camila, carl, carla, carlos, carmen, carol,
  caroline, carter, catherine, cecilia, charles, charlie, charlotte, chen, chloe, chris,
  christian, christina, claire, clara, cody, colin, connor, cooper, craig, cynthia, daisy, dale,
  daniel, daniela, david, dawn, dean, deborah, dennis, derek, diana, diego, dominic, donald,
  dylan, edward, eleanor, elena, eli, elijah, elizabeth, ella, ellie, emily, emma, eric, erik,
  esther, ethan, eva, evelyn, ezra, fatima, felix, fernando, fiona, frank, gabriel, gabriela,
  gary, george, georgia, grace, greg, hana, hannah, harold, harper, harry, hazel, heather,
  helen, henry, hiro, hugo, hunter, ian, isaac, isabel, isabella, ivan, jack, jackson, jacob,
  jade, james, jamie, jane, janet, jasmine, jason, javier, jay, jayden, jean, jennifer, jeremy,
  jessica, jesus, jill, joan, joe, john, jonathan, jordan, jorge, jose, joseph, joshua, joy,
  juan, judith, julia, julian, justin, kai, karen, kate, katherine, kathy, kayla, keith, kelly,
  kenji, kevin, kim, kyle, laura, lauren, layla, leah, lena, leo, leon, liam, lily, linda,
  lisa, logan, lois, lorenzo, louis, lucas, lucia, lucy, luis, luke, luna, lydia, madison,
  maria, mariana, mark, martin, mary, mason, mateo, matthew, maya, megan, mei, melissa, mia,
  michael, michelle, miguel, mila, miles, mohammed, morgan, nadia, naomi, natalie, nathan, nina,
  noah, nora, oliver, olivia, omar, oscar, owen, pablo, pamela, patricia, patrick, paul, paula,
  pedro, peter, philip, priya, rachel, rafael, raj, ralph, raymond, rebecca, richard, riley,
  rita, robert, robin, roger, rosa, rose, ruby, ryan, sam, samantha, samuel, sandra, sara,
  sarah, scarlett, sean, sebastian, sergio, simon, sofia, sophia, sophie, stella, stephen,
  steve, susan, tanya, taylor, teresa, thomas, tim, timothy, tina, tom, tony, tyler, valentina,
  vanessa, victor, victoria, vincent, violet, walter, wayne, william, wyatt, xavier, yuki, yusuf,
  zachary, zara, zoe]
rooms: [kitchen, living room, bedroom, master bedroom, guest room, bathroom, dining room,
  office, study, hallway, corridor, entrance, garage, garden, balcony, laundry room, pantry,
  basement, attic, library, playroom, kids room, lobby, reception, storage room, utility room,
  terrace, patio, porch, closet room, gym, music room, tv room]
placements: [kitchen table, dining table, coffee table, side table, bedside table, nightstand,
  desk, office desk, counter, kitchen counter, bar, sink, dishwasher, fridge, refrigerator,
  freezer, oven, microwave, stove, cupboard, kitchen cabinet, cabinet, shelf, bookshelf,
  bookcase, cupboard shelf, pantry shelf, drawer, dresser, wardrobe, sideboard, tv stand,
  cabinet top, couch, sofa, armchair, bed, chair, stool, bench, windowsill, piano, counter top,
  island, trash bin, laundry basket, washing machine, dryer, storage rack, shoe rack, tool
  shelf, workbench, vanity, bathtub, shower, toilet, bathroom sink, end table, console table,
  buffet, display cabinet, filing cabinet, small table, big table, round table, long table,
  tea table, ottoman, chest, plant stand, coat rack, tray table, high table, low table, table]
locations: [door, front door, back door, main door, exit, entrance door, kitchen door, window,
  fireplace, corner, staircase, stairs, elevator, lamp, plant, floor lamp, television, tv,
  mirror, radiator, charging station, coat hanger, hall tree, umbrella stand, fountain, gate,
  garden gate, doorway, wall, painting, aquarium, clock, heater, fan, curtains, carpet, rug]
objects:
  drinks: {singular: drink, items: [coke, soda, water, juice, orange juice, apple juice,
    milk, beer, wine, red wine, tea, iced tea, coffee, lemonade, sprite, fanta, pepsi,
    energy drink, chocolate milk, grape juice, sparkling water, water bottle, juice pack,
    soy milk, kombucha, root beer, ginger ale, smoothie]}
  snacks: {singular: snack, items: [chips, pringles, crackers, cookies, biscuits, pretzels,
    popcorn, chocolate, chocolate bar, candy, gum, nuts, peanuts, granola bar, cereal bar,
    potato chips, tortilla chips, gummy bears, cheese puffs, jelly, muffin, donut]}
  fruits: {singular: fruit, items: [apple, banana, orange, pear, peach, plum, lemon, lime,
    grapes, strawberry, kiwi, mango, pineapple, watermelon, melon, cherries, avocado,
    tangerine, apricot, blueberries, coconut, papaya]}
  food: {singular: food, items: [bread, pasta, rice, cereal, soup, noodles, pizza, sandwich,
    tuna can, tomato soup, beans, corn, cheese, butter, eggs, yogurt, ham, sausages, sugar,
    salt, pepper, flour, honey, jam, peanut butter, ketchup, mustard, mayonnaise, olive oil,
    vinegar, spaghetti, oatmeal, crackers box, cornflakes, tomato sauce, potatoes, onion,
    carrot, tomato, cucumber, lettuce, broccoli, garlic]}
  cleaning supplies: {singular: cleaning supply, items: [sponge, soap, dish soap, detergent,
    cleanser, bleach, cloth, towel, paper towels, toilet paper, brush, scrub brush, spray
    bottle, broom, dustpan, mop, trash bag, glass cleaner, hand soap, shampoo, toothpaste,
    toothbrush, tissues, wipes]}
  dishes: {singular: dish, items: [plate, bowl, cup, mug, glass, wine glass, fork, knife,
    spoon, chopsticks, tray, pan, pot, kettle, teapot, jar, bottle, lid, cutting board,
    ladle, spatula, whisk, baking tray, thermos, lunch box, container]}
  toys: {singular: toy, items: [ball, tennis ball, soccer ball, teddy bear, doll, puzzle,
    toy car, blocks, rubik cube, yoyo, kite, frisbee, action figure, dice, cards, stuffed
    animal, robot toy, marbles, baseball, basketball]}
  personal items: {singular: personal item, items: [wallet, keys, phone, cell phone, glasses,
    sunglasses, watch, umbrella, bag, backpack, purse, book, notebook, pen, pencil, laptop,
    tablet, charger, headphones, earphones, remote, remote control, camera, hat, cap, scarf,
    gloves, jacket, shoes, slippers, magazine, newspaper, passport, id card, comb, hairbrush,
    perfume, lipstick, pills, medicine, bandage]}
  tools: {singular: tool, items: [hammer, screwdriver, wrench, pliers, drill, tape, scissors,
    flashlight, batteries, light bulb, measuring tape, glue, nails, screws, saw, ruler]}
  containers: {singular: container, items: [box, basket, bucket, crate, tin, can, carton,
    paper bag, plastic bag, shopping bag, storage box, bin]}
  decorations: {singular: decoration, items: [vase, candle, picture frame, flower pot,
    flowers, figurine, photo, lamp shade, pillow, cushion, blanket]}
  clothes: {singular: piece of clothing, items: [shirt, t shirt, trousers, pants, jeans, shorts,
    skirt, dress, socks, sweater, jumper, hoodie, coat, raincoat, belt, tie, pyjamas, underwear,
    sneakers, boots, sandals, bathrobe, apron, uniform, vest]}
  electronics: {singular: device, items: [mouse, keyboard, monitor, speaker, radio, router,
    game controller, joystick, usb stick, hard drive, power bank, cable, extension cord, alarm
    clock, calculator, smartwatch, e reader, printer, webcam, microphone]}
  kitchenware: {singular: kitchen item, items: [napkins, napkin, tablecloth, placemat, oven mitt,
    dish towel, colander, grater, peeler, rolling pin, can opener, bottle opener, corkscrew,
    salad bowl, serving dish, pitcher, jug, carafe, coffee pot, toaster, blender, mixer, kettle
    lid, aluminium foil, cling film, baking paper, sieve, tongs]}
  stationery: {singular: office item, items: [stapler, paper clips, envelope, marker, highlighter,
    eraser, sharpener, folder, binder, sticky notes, notepad, letter, documents, post, calendar,
    diary, map, ticket, keychain, key lanyard]}
  bathroom items: {singular: bathroom item, items: [towel rack, bath towel, hand towel, razor,
    shaving cream, deodorant, hair dryer, lotion, sunscreen, cotton swabs, nail clipper, bath
    mat, shower gel, conditioner, mouthwash, dental floss, soap dispenser, toilet brush]}
gestures: [waving, raising their left arm, raising their right arm, raising their arms,
  pointing to the left, pointing to the right, pointing at the door, clapping, nodding,
  calling, shaking their head, holding a cup, holding a phone, drinking, eating, reading,
  talking on the phone, crossing their arms]
poses: [sitting, standing, lying down, sitting on a chair, standing by the wall, kneeling,
  bending over, leaning on the table]
clothes: [a red shirt, a blue shirt, a white shirt, a black shirt, a green jacket, a yellow
  t shirt, a grey sweater, a black jacket, glasses, a hat, a cap, a white coat, a blue dress,
  a red dress, jeans, a tie, a scarf, sunglasses, an orange hoodie, a striped shirt]
tell: [the time, the date, the day of the week, the day of the month, your name, the name of your
  team, your team's name, your team's country, your team's affiliation, a joke, the weather,
  the temperature, tomorrow's date, what day is today, what day is tomorrow, something about
  yourself, the name of the city, the current time, your age, a fun fact]
questions: [what is the capital of germany, how many legs does a spider have, who invented
  the telephone, what is the tallest mountain, which is the biggest ocean, how old are you,
  what is your favourite colour, where are you from, what can you do, who built you]
