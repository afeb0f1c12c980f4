vpipe: 1
name: ncc_match
doc: Finds the template image (--set template=FILE) in every image of the input folder with the custom.NccMatch example plugin.
variables:
  template: {doc: "The template image to find (grayscale is read)", required: true}

source: {type: io.ImageFolder, params: {dir: "${input}", mode: grayscale}}
stages:
  - {id: tpl, type: io.ImageFile, params: {path: "${template}", mode: grayscale}}
  - id: match
    type: custom.NccMatch
    in: {image: source.image, template: tpl.image}
    params: {min_score: 0.5}
sinks:
  - {type: io.JsonLines, in: {match: match.match}, params: {path: "${output}/results.jsonl"}}
